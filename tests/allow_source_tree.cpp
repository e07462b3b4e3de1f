// Linked into every test program: the fixtures under tests/ name files elsewhere in the source
// tree (tests/sim/data/house_mission.json names ../../../specs/house_search/...), which the
// confinement of named files refuses unless the user allows the folder. The tests allow the
// source tree as a user would with --allow-outside; the confinement tests reset the list.
#include "pdbt/logic/confine.hpp"

namespace {

const bool kSourceTreeAllowed = [] {
  pdbt::logic::set_allowed_outside({PDBT_SOURCE_DIR});
  return true;
}();

}  // namespace
