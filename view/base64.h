#pragma once
// Base64 (RFC 4648, with padding) of raw bytes: how the viewer's pages carry
// arrays of numbers (view/view_page.h).

#include <cstddef>
#include <string>

namespace kg::view {

std::string Base64(const void* data, std::size_t bytes);

}  // namespace kg::view
