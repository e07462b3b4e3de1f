#pragma once
// File names made from names an input chose (a floor's name becomes FLOOR.svg). Such a name may
// hold "/", "..", a leading dot or control characters; written as it is, it would put a file
// outside the folder pdbt writes into, or hide it.
#include <string>
#include <vector>

namespace pdbt::logic {

/// One file name per name, in order: letters, digits, '-', '_' and '.' are kept, every other
/// byte becomes '_', a leading '.' becomes '_', an empty name becomes "_". Names that come out
/// equal ("a/b" and "a_b") are made distinct by "-2", "-3", ... before `extension`, which is
/// appended to every name ("" for none).
std::vector<std::string> file_names_for(const std::vector<std::string>& names,
                                        const std::string& extension);

}  // namespace pdbt::logic
