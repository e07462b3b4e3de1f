#include "pdbt/logic/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

#include "pdbt/logic/diagnostic_codes.hpp"

namespace pdbt::logic {
namespace {

namespace fs = std::filesystem;

const char* kind_of(fs::file_type type) {
  switch (type) {
    case fs::file_type::directory:
      return "a directory";
    case fs::file_type::fifo:
      return "a FIFO";
    case fs::file_type::socket:
      return "a socket";
    case fs::file_type::block:
    case fs::file_type::character:
      return "a device";
    default:
      return "not a regular file";
  }
}

void report(std::vector<Diagnostic>& diagnostics, const std::string& path, const char* code,
            std::string message) {
  diagnostics.push_back({Severity::Error, {path, 0, 0}, std::move(message), {}, code});
}

std::string too_large_message() {
  return "cannot read the file: it is larger than the " + std::to_string(kMaxInputFileBytes >> 20) +
         " MiB limit for inputs";
}

// Closes the descriptor on every path out of read_input_file.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

// Reads at most kMaxInputFileBytes + 1 bytes, so an oversized file is noticed without reading it.
std::optional<std::string> read_capped(int fd) {
  std::string out;
  char buffer[1 << 16];
  while (out.size() <= kMaxInputFileBytes) {
    ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) return std::nullopt;
    if (n == 0) break;
    out.append(buffer, static_cast<std::size_t>(n));
  }
  return out;
}

}  // namespace

std::optional<std::string> read_input_file(const std::string& path,
                                           std::vector<Diagnostic>& diagnostics) {
  std::error_code error;
  fs::file_status status = fs::status(path, error);
  if (error || !fs::exists(status)) {
    report(diagnostics, path, codes::kIoCannotRead, "cannot read the file");
    return std::nullopt;
  }
  if (!fs::is_regular_file(status)) {
    report(diagnostics, path, codes::kIoNotAFile,
           std::string("cannot read the file: it is ") + kind_of(status.type()) +
               ", not a regular file");
    return std::nullopt;
  }
  // O_NONBLOCK: should the path become a FIFO between the check and the open, open returns.
  Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  struct stat info {};
  if (file.fd < 0 || ::fstat(file.fd, &info) != 0) {
    report(diagnostics, path, codes::kIoCannotRead, "cannot read the file");
    return std::nullopt;
  }
  if (!S_ISREG(info.st_mode)) {
    report(diagnostics, path, codes::kIoNotAFile, "cannot read the file: it is not a regular file");
    return std::nullopt;
  }
  if (static_cast<std::uintmax_t>(info.st_size) > kMaxInputFileBytes) {
    report(diagnostics, path, codes::kIoTooLarge, too_large_message());
    return std::nullopt;
  }
  auto text = read_capped(file.fd);
  if (!text) {
    report(diagnostics, path, codes::kIoCannotRead, "cannot read the file");
  } else if (text->size() > kMaxInputFileBytes) {
    report(diagnostics, path, codes::kIoTooLarge, too_large_message());
    text.reset();
  }
  return text;
}

}  // namespace pdbt::logic
