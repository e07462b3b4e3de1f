#pragma once
// A trace written tick by tick (docs/trace-format.md), so that a long run never holds its whole
// trace: `pdbt run` with max_ticks 10^7 streams in constant memory. The document is the one
// to_json(Trace) describes, its keys in reading order: format, version, source, mission, nodes,
// ticks, result, extra. Strings that are not valid UTF-8 are written with U+FFFD in their place.
#include <cstddef>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "pdbt/bt/trace.hpp"

namespace pdbt::bt {

/// One tick of a trace as JSON (the TICK of trace.hpp).
nlohmann::json to_json(const TraceTick& tick);

class TraceStreamWriter {
 public:
  /// Writes to `out`, which must outlive the writer.
  explicit TraceStreamWriter(std::ostream& out) : out_(out) {}

  /// Writes the header of `trace` (its ticks are not read) before the first tick.
  void tick(const Trace& header, const TraceTick& tick);
  /// Closes the document; `header` gives the header if no tick was written, `extra` the
  /// trailing extra object (null: none).
  void finish(const Trace& header, const nlohmann::json& extra = nullptr);

 private:
  void begin(const Trace& header);

  std::ostream& out_;
  bool begun_ = false;
  std::size_t ticks_ = 0;
  std::string last_root_ = "IDLE";
};

}  // namespace pdbt::bt
