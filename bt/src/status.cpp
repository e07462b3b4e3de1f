#include "pdbt/bt/status.hpp"

namespace pdbt::bt {

const char* to_string(Status status) {
  switch (status) {
    case Status::Idle:
      return "IDLE";
    case Status::Running:
      return "RUNNING";
    case Status::Success:
      return "SUCCESS";
    case Status::Failure:
      return "FAILURE";
    case Status::Skipped:
      return "SKIPPED";
  }
  return "?";
}

std::optional<Status> parse_status(std::string_view text) {
  for (Status s :
       {Status::Idle, Status::Running, Status::Success, Status::Failure, Status::Skipped}) {
    if (text == to_string(s)) return s;
  }
  return std::nullopt;
}

}  // namespace pdbt::bt
