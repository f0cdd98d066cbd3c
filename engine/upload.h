#pragma once
// Load-time transfers: data into device-local buffers and images through a staging buffer, on a
// one-shot command buffer that is waited for. Not for the frame loop.
#include <cstdint>
#include <span>
#include <string>

#include "engine/handles.h"
#include "engine/resources.h"

namespace likeness::engine {

class Context;

class Uploader {
 public:
  explicit Uploader(Context& context);

  // A device-local buffer with `usage` (TRANSFER_DST added) holding `bytes`.
  Buffer make_buffer(std::span<const std::byte> bytes, VkBufferUsageFlags usage, const std::string& name);
  // A sampled RGBA8 texture (rows top-down), left in SHADER_READ_ONLY_OPTIMAL.
  Image make_texture_rgba8(uint32_t width, uint32_t height, std::span<const uint8_t> pixels,
                           const std::string& name);

 private:
  template <typename Record>
  void run_once(Record&& record);

  Context& context_;
  UniqueCommandPool pool_;
};

template <typename T>
std::span<const std::byte> as_bytes_of(std::span<const T> values) {
  return std::as_bytes(values);
}

}  // namespace likeness::engine
