// Base64 (RFC 4648, with padding) for glTF data URIs (namespace gestalt::internal).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace gestalt::internal {

// The base64 text of `bytes`.
std::string Base64Encode(std::string_view bytes);
// The bytes `text` encodes; nullopt when it is not valid padded base64.
std::optional<std::string> Base64Decode(std::string_view text);

}  // namespace gestalt::internal
