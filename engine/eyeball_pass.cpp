#include "engine/eyeball_pass.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/context.h"
#include "engine/mesh_pipeline.h"
#include "engine/upload.h"
#include "shaders/eyeball_frag.spv.h"
#include "shaders/eyeball_vert.spv.h"
#include "shared/avatar_params.h"

namespace likeness::engine {

static_assert(sizeof(gpu::EyeballParams) == 64);

namespace {

struct SphereVertex {
  float x, y, z, u, v;
};

// Rings of constant angle from the +z pole (the pupil), so the front is finely tessellated where
// the iris is; uv is the front-view projection described in the header.
void make_unit_sphere(uint32_t rings, uint32_t segments, std::vector<SphereVertex>& vertices,
                      std::vector<uint32_t>& indices) {
  const double pi = std::numbers::pi;
  for (uint32_t r = 0; r <= rings; ++r) {
    const double theta = pi * double(r) / double(rings);
    for (uint32_t s = 0; s <= segments; ++s) {
      const double phi = 2.0 * pi * double(s) / double(segments);
      const double x = std::sin(theta) * std::cos(phi), y = std::sin(theta) * std::sin(phi), z = std::cos(theta);
      // Back hemisphere: the rim of the texture's disc.
      const double px = z >= 0.0 ? x : std::cos(phi), py = z >= 0.0 ? y : std::sin(phi);
      vertices.push_back({float(x), float(y), float(z), float(0.5 + 0.5 * px), float(0.5 - 0.5 * py)});
    }
  }
  const uint32_t row = segments + 1;
  for (uint32_t r = 0; r < rings; ++r)
    for (uint32_t s = 0; s < segments; ++s) {
      const uint32_t a = r * row + s, b = a + 1, c = a + row, d = c + 1;
      if (r != 0) indices.insert(indices.end(), {a, c, b});
      if (r + 1 != rings) indices.insert(indices.end(), {b, c, d});
    }
}

}  // namespace

glm::mat4 eye_from_gaze(const glm::vec3& centre, float radius, const Gaze& gaze) {
  // Yaw about +y turns +z toward +x; pitch about -x turns it toward +y.
  glm::mat4 m = glm::translate(glm::mat4(1.0f), centre);
  m = glm::rotate(m, glm::radians(gaze.yaw_degrees), glm::vec3(0.0f, 1.0f, 0.0f));
  m = glm::rotate(m, glm::radians(gaze.pitch_degrees), glm::vec3(-1.0f, 0.0f, 0.0f));
  return glm::scale(m, glm::vec3(radius));
}

EyeballPass::EyeballPass(Context& context, Uploader& uploader, std::span<const EyeballDesc> eyes,
                         VkSampleCountFlagBits samples, VkFormat color_format, VkFormat depth_format)
    : context_(context), samples_(samples), color_format_(color_format), depth_format_(depth_format) {
  const uint32_t max_side = context.limits().maxImageDimension2D;
  for (size_t i = 0; i < eyes.size(); ++i) {
    const EyeballDesc& e = eyes[i];
    const std::string which = "eyeball " + std::to_string(i);
    if (!(std::isfinite(e.radius) && e.radius > 0.0f))
      throw std::invalid_argument(which + " has radius " + std::to_string(e.radius) + "; it must be positive");
    if (!(std::isfinite(e.centre.x) && std::isfinite(e.centre.y) && std::isfinite(e.centre.z)))
      throw std::invalid_argument(which + " has a non-finite centre");
    if (e.texture_width == 0 || e.texture_height == 0) throw std::invalid_argument(which + " has an empty texture");
    if (e.texture_width > max_side || e.texture_height > max_side)
      throw std::invalid_argument(which + " texture is larger than this device's " + std::to_string(max_side) +
                                  " per side");
    if (e.texture_rgba.size() != size_t(e.texture_width) * e.texture_height * 4)
      throw std::invalid_argument(which + " texture has " + std::to_string(e.texture_rgba.size()) +
                                  " bytes for " + std::to_string(e.texture_width) + "x" +
                                  std::to_string(e.texture_height) + " RGBA pixels");
  }
  sampler_ = make_linear_sampler(context, "eyeball_sampler");
  const VkDescriptorSetLayoutBinding binding{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                             VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  for (size_t i = 0; i < eyes.size(); ++i) {
    const EyeballDesc& e = eyes[i];
    const std::string name = "eyeball" + std::to_string(i);
    Eye eye{e.centre, e.radius,
            uploader.make_texture_rgba8(e.texture_width, e.texture_height, e.texture_rgba, name + "_texture"),
            make_single_descriptor_set(context, {&binding, 1}, name)};
    write_sampled_image(context, eye.descriptors.set, 0, sampler_, eye.texture.view());
    const glm::vec3 lo = e.centre - glm::vec3(e.radius), hi = e.centre + glm::vec3(e.radius);
    lo_ = i == 0 ? lo : glm::min(lo_, lo);
    hi_ = i == 0 ? hi : glm::max(hi_, hi);
    eyes_.push_back(std::move(eye));
  }
  if (eyes_.empty()) return;  // nothing to draw: no pipeline either

  std::vector<SphereVertex> vertices;
  std::vector<uint32_t> indices;
  make_unit_sphere(kRings, kSegments, vertices, indices);
  vertices_ = uploader.make_buffer(std::as_bytes(std::span(vertices)), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                   "eyeball_vertices");
  indices_ = uploader.make_buffer(std::as_bytes(std::span(indices)), VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                                  "eyeball_indices");
  index_count_ = static_cast<uint32_t>(indices.size());

  layout_ = make_pipeline_layout(context, eyes_[0].descriptors.layout, VK_SHADER_STAGE_VERTEX_BIT,
                                 sizeof(gpu::EyeballParams), "eyeball_pipeline_layout");
  pipeline_ = make_pipeline(samples);
}

UniquePipeline EyeballPass::make_pipeline(VkSampleCountFlagBits samples) const {
  const UniqueShaderModule vert = make_shader_module(context_, likeness_spirv_eyeball_vert, "eyeball_vert");
  const UniqueShaderModule frag = make_shader_module(context_, likeness_spirv_eyeball_frag, "eyeball_frag");
  const VkVertexInputBindingDescription vertex_binding{0, sizeof(SphereVertex), VK_VERTEX_INPUT_RATE_VERTEX};
  const std::array<VkVertexInputAttributeDescription, 2> attributes{{
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
      {1, 0, VK_FORMAT_R32G32_SFLOAT, 12},
  }};
  const MeshPipelineDesc desc{.vertex = vert, .fragment = frag, .layout = layout_, .bindings = {&vertex_binding, 1},
                              .attributes = attributes, .samples = samples, .color_format = color_format_,
                              .depth_format = depth_format_};
  return make_mesh_pipeline(context_, desc, samples == samples_ ? "eyeball_pipeline" : "eyeball_face_space_pipeline");
}

void EyeballPass::record(VkCommandBuffer cmd, const glm::mat4& clip_from_model, const Gaze& gaze) const {
  draw(cmd, pipeline_, {&clip_from_model, 1}, gaze);  // one matrix: the same for every eye
}

void EyeballPass::create_face_space_pipeline() {
  if (eyes_.empty() || samples_ == VK_SAMPLE_COUNT_1_BIT || face_space_pipeline_) return;
  face_space_pipeline_ = make_pipeline(VK_SAMPLE_COUNT_1_BIT);
}

void EyeballPass::record_face_space(VkCommandBuffer cmd, std::span<const glm::mat4> clip_from_model_per_eye,
                                    const Gaze& gaze) const {
  if (eyes_.empty()) return;
  if (clip_from_model_per_eye.size() != eyes_.size())
    throw std::logic_error("eyeball face space: " + std::to_string(clip_from_model_per_eye.size()) +
                           " matrices for " + std::to_string(eyes_.size()) + " eyes");
  if (samples_ != VK_SAMPLE_COUNT_1_BIT && !face_space_pipeline_)
    throw std::logic_error("eyeball record_face_space before create_face_space_pipeline");
  draw(cmd, samples_ == VK_SAMPLE_COUNT_1_BIT ? pipeline_.get() : face_space_pipeline_.get(), clip_from_model_per_eye,
       gaze);
}

void EyeballPass::draw(VkCommandBuffer cmd, VkPipeline pipeline, std::span<const glm::mat4> clip_from_model_per_eye,
                       const Gaze& gaze) const {
  if (eyes_.empty()) return;
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
  const VkBuffer buffer = vertices_.get();
  const VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &buffer, &offset);
  vkCmdBindIndexBuffer(cmd, indices_, 0, VK_INDEX_TYPE_UINT32);
  for (size_t i = 0; i < eyes_.size(); ++i) {
    const Eye& eye = eyes_[i];
    const gpu::EyeballParams params{clip_from_model_per_eye[clip_from_model_per_eye.size() == 1 ? 0 : i] *
                                    eye_from_gaze(eye.centre, eye.radius, gaze)};
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &eye.descriptors.set, 0, nullptr);
    vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(params), &params);
    vkCmdDrawIndexed(cmd, index_count_, 1, 0, 0, 0);
  }
}

}  // namespace likeness::engine
