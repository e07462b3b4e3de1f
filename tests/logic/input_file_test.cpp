// read_input_file: only regular files are read, nothing blocks, and each failure has its code.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "pdbt/logic/diagnostic_codes.hpp"
#include "pdbt/logic/input_file.hpp"
#include "pdbt/logic/parser.hpp"

using namespace pdbt::logic;

namespace {

namespace fs = std::filesystem;

// A fresh directory under the system's temporary directory, removed at the end of the test.
struct TempDir {
  fs::path path =
      fs::temp_directory_path() / ("pdbt_input_" + std::to_string(::getpid()) + "_" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

// Reads `path`, expecting one error with `code` and at most a second for the whole call.
void expect_rejected(const fs::path& path, const char* code) {
  std::vector<Diagnostic> diagnostics;
  auto start = std::chrono::steady_clock::now();
  auto text = read_input_file(path.string(), diagnostics);
  auto elapsed = std::chrono::steady_clock::now() - start;
  EXPECT_FALSE(text.has_value());
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(diagnostics[0].code, code);
  EXPECT_EQ(diagnostics[0].location.file, path.string());
  EXPECT_LT(elapsed, std::chrono::seconds(1));
}

}  // namespace

TEST(InputFile, ReadsARegularFile) {
  TempDir dir;
  std::ofstream(dir.path / "a.policy") << "atoms { a }";
  std::vector<Diagnostic> diagnostics;
  auto text = read_input_file((dir.path / "a.policy").string(), diagnostics);
  ASSERT_TRUE(text.has_value());
  EXPECT_EQ(*text, "atoms { a }");
  EXPECT_TRUE(diagnostics.empty());
}

TEST(InputFile, MissingFileIsCannotRead) {
  TempDir dir;
  expect_rejected(dir.path / "missing.policy", codes::kIoCannotRead);
  std::vector<Diagnostic> diagnostics;
  read_input_file("missing.policy", diagnostics);
  EXPECT_EQ(format(diagnostics.at(0)), "missing.policy: error: cannot read the file");
}

TEST(InputFile, DirectoryIsRejectedAsNotAFile) {
  TempDir dir;
  expect_rejected(dir.path, codes::kIoNotAFile);
  std::vector<Diagnostic> diagnostics;
  read_input_file(dir.path.string(), diagnostics);
  EXPECT_NE(diagnostics.at(0).message.find("a directory"), std::string::npos);
}

TEST(InputFile, FifoIsRejectedWithoutBlocking) {
  TempDir dir;
  fs::path fifo = dir.path / "pipe.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_rejected(fifo, codes::kIoNotAFile);
}

TEST(InputFile, FileOverTheCapIsTooLargeAndTheMessageNamesTheCap) {
  TempDir dir;
  fs::path big = dir.path / "big.json";
  std::ofstream(big).close();
  fs::resize_file(big, kMaxInputFileBytes + 1);  // sparse: no disk used
  expect_rejected(big, codes::kIoTooLarge);
  std::vector<Diagnostic> diagnostics;
  read_input_file(big.string(), diagnostics);
  EXPECT_NE(diagnostics.at(0).message.find("64 MiB"), std::string::npos);
}

TEST(InputFile, PolicyLoaderRejectsAFifoThroughTheReader) {
  TempDir dir;
  fs::path fifo = dir.path / "p.policy";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto result = parse_policy_file(fifo.string());
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.diagnostics.at(0).code, codes::kIoNotAFile);
}
