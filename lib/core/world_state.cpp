#include "ssltool/core/world_state.hpp"

namespace ssl {

std::string_view toString(TeamColor team) { return team == TeamColor::kYellow ? "yellow" : "blue"; }

}  // namespace ssl
