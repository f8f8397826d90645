// Parsing a protobuf payload that came from the wire or a file, which may be anything.
#pragma once

#include <cstddef>
#include <limits>
#include <string_view>

namespace ssl {

/// ParseFromArray, without the line libprotobuf logs to stderr for a missing required field: a
/// broken packet is `false` for the caller to count or skip, not a message on the user's terminal.
template <typename Message>
bool parseWhole(Message& message, std::string_view payload) {
  return payload.size() <= static_cast<std::size_t>(std::numeric_limits<int>::max()) &&
         message.ParsePartialFromArray(payload.data(), static_cast<int>(payload.size())) && message.IsInitialized();
}

}  // namespace ssl
