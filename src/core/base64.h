// Base64 (RFC 4648, section 4: the standard alphabet with '=' padding), for the data: URIs of the
// case report's embedded images and video (docs/case.md).
#pragma once

#include <string>
#include <string_view>

namespace sideswipe::core {

/// `bytes` encoded as Base64 with padding, no line breaks.
std::string Base64Encode(std::string_view bytes);

}  // namespace sideswipe::core
