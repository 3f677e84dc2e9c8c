#pragma once
// Base64 (RFC 4648, with padding) of raw bytes: how the viewer page carries its binary arrays
// (little-endian float32 / int16 / uint8) in a few characters per value instead of JSON numbers.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ompl_kino_ro::cli {

std::string base64(const void* data, std::size_t bytes);

/// The bytes of a vector of numbers, as the host stores them (little-endian on every target we build for).
template <typename T>
std::string base64(const std::vector<T>& values) {
  return base64(values.data(), values.size() * sizeof(T));
}

}  // namespace ompl_kino_ro::cli
