// libFuzzer harness for the BT.CPP XML loader, the tree builder, the XML writer and a few ticks
// of the executor (fuzz/README.md). Any input must give a value or located diagnostics, never a
// crash, a hang or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string>

#include "pdbt/bt/executor.hpp"
#include "pdbt/bt/tree.hpp"
#include "pdbt/bt/xml.hpp"

namespace {

class ByteOracle final : public pdbt::bt::Oracle {
 public:
  ByteOracle(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  pdbt::bt::Status leaf_outcome(int, pdbt::bt::StatusMask allowed) override {
    for (int i = 0; i < 3; ++i) {
      auto s = static_cast<pdbt::bt::Status>(1 + (next() + i) % 3);
      if (pdbt::bt::contains(allowed, s)) return s;
    }
    return pdbt::bt::Status::Failure;
  }
  bool gate_open(int) override { return next() & 1; }

 private:
  unsigned next() { return size_ ? data_[pos_++ % size_] : 0; }
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  pdbt::bt::XmlLoadOptions options;
  options.root_dir = "/nonexistent-fuzz-root";  // includes must not read the file system
  auto doc = pdbt::bt::load_xml_text(text, "fuzz.xml", options);
  if (!doc.ok()) return 0;
  auto again = pdbt::bt::load_xml_text(pdbt::bt::write_xml(*doc.value), "fuzz.xml", options);
  if (!again.ok()) __builtin_trap();  // whatever loads must load again after writing
  auto tree = pdbt::bt::build_tree(*doc.value);
  if (!tree.ok() || tree.value->nodes.size() > 2000) return 0;
  pdbt::bt::Executor executor(*tree.value, 4);
  pdbt::bt::TreeState state = pdbt::bt::initial_state(*tree.value);
  ByteOracle oracle(data, size);
  pdbt::bt::TickInput input{nullptr, nullptr, &oracle};
  pdbt::bt::TickResult result;
  for (int i = 0; i < 8; ++i) executor.tick(state, input, result);
  return 0;
}
