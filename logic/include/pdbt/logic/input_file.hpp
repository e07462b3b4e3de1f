#pragma once
// Reading an input file: the one routine every loader uses, so that every command rejects a
// directory, a FIFO or an oversized file the same way, with the same coded diagnostics.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pdbt/logic/diagnostic.hpp"

namespace pdbt::logic {

/// No input pdbt reads comes near this; a larger file is a mistake (a log, a disk image).
inline constexpr std::uintmax_t kMaxInputFileBytes = 64u << 20;

/// The bytes of the regular file at `path`, or nullopt and one error located at `path`:
///   io/cannot-read  "cannot read the file" (missing, unreadable)
///   io/not-a-file   a directory, FIFO, socket or device; it is never opened, so a FIFO with no
///                   writer cannot block the caller
///   io/too-large    more than kMaxInputFileBytes (the message names the cap)
std::optional<std::string> read_input_file(const std::string& path,
                                           std::vector<Diagnostic>& diagnostics);

}  // namespace pdbt::logic
