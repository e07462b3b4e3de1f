#include "abandoned_exit.hpp"

#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace pdbt::cli {

int end_now_if_abandoned(const mc::McStats& stats, int code) {
  if (!stats.abandoned()) return code;
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  std::_Exit(code);
}

}  // namespace pdbt::cli
