#include "engine/face_renderer.h"

#include <array>
#include <stdexcept>
#include <string>

#include "engine/context.h"
#include "engine/frames.h"
#include "engine/mesh_pipeline.h"
#include "engine/rendering_begin.h"
#include "engine/vk_check.h"
#include "shared/face_params.h"

namespace likeness::engine {

static_assert(sizeof(gpu::FaceParams) == 80, "FaceParams layout must match the GLSL block");
static_assert(offsetof(gpu::FaceParams, light) == 64);

namespace {

VkClearColorValue as_clear_value(const glm::vec4& c) { return {{c.r, c.g, c.b, c.a}}; }

}  // namespace

void validate_face_mesh(const FaceMeshData& mesh, const MotionModelData& model) {
  if (mesh.uvs.size() != size_t(model.vertex_count) * 2)
    throw std::invalid_argument("face mesh has " + std::to_string(mesh.uvs.size() / 2) + " texture coordinates for " +
                                std::to_string(model.vertex_count) + " vertices");
  if (mesh.indices.empty() || mesh.indices.size() % 3 != 0)
    throw std::invalid_argument("face mesh index count " + std::to_string(mesh.indices.size()) +
                                " is not a positive multiple of 3");
  for (size_t i = 0; i < mesh.indices.size(); ++i)
    if (mesh.indices[i] >= model.vertex_count)
      throw std::invalid_argument("face mesh index " + std::to_string(mesh.indices[i]) + " at position " +
                                  std::to_string(i) + " is out of range (" + std::to_string(model.vertex_count) +
                                  " vertices)");
}

void validate_texture(const TextureView& texture, uint32_t max_side, const std::string& what) {
  if (texture.width == 0 || texture.height == 0) throw std::invalid_argument(what + " is empty");
  if (texture.width > max_side || texture.height > max_side)
    throw std::invalid_argument(what + " is " + std::to_string(texture.width) + "x" + std::to_string(texture.height) +
                                "; this device takes at most " + std::to_string(max_side) +
                                " per side (scale the image down)");
  if (texture.rgba.size() != size_t(texture.width) * texture.height * 4)
    throw std::invalid_argument(what + " has " + std::to_string(texture.rgba.size()) + " bytes for " +
                                std::to_string(texture.width) + "x" + std::to_string(texture.height) +
                                " RGBA pixels");
}

FaceRenderer::FaceRenderer(Context& context, const MotionModelData& model, const FaceMeshData& mesh,
                           const TextureView& texture, const RenderSettings& settings)
    : context_(context),
      settings_(settings),
      samples_(pick_sample_count(settings.samples, context.info().color_depth_sample_counts)),
      uploader_(context),
      motion_(context, uploader_, model),
      bounds_(model) {
  validate_face_mesh(mesh, model);
  validate_texture(texture, context.limits().maxImageDimension2D, "face texture");

  uvs_ = uploader_.make_buffer(std::as_bytes(std::span(mesh.uvs)), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "face_uvs");
  indices_ = uploader_.make_buffer(std::as_bytes(std::span(mesh.indices)), VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                                   "face_indices");
  index_count_ = static_cast<uint32_t>(mesh.indices.size());
  albedo_ = uploader_.make_texture_rgba8(texture.width, texture.height, texture.rgba, "face_albedo");

  sampler_ = make_linear_sampler(context, "face_albedo_sampler");
  pass_ = make_face_pass(context, sampler_, albedo_.view(), samples_, kColorFormat, kDepthFormat, "face");
  create_targets(settings.width, settings.height);
}

void FaceRenderer::create_targets(uint32_t width, uint32_t height) {
  if (width == 0 || height == 0 || width > context_.limits().maxImageDimension2D ||
      height > context_.limits().maxImageDimension2D)
    throw std::invalid_argument("render size " + std::to_string(width) + "x" + std::to_string(height) +
                                " is outside what the device supports");
  ImageDesc resolved{width, height, kColorFormat,
                     VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                         VK_IMAGE_USAGE_SAMPLED_BIT,
                     VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_COLOR_BIT};
  resolved_ = Image(context_, resolved, "face_color_resolved");
  if (samples_ != VK_SAMPLE_COUNT_1_BIT) {
    ImageDesc msaa{width, height, kColorFormat,
                   VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT, samples_,
                   VK_IMAGE_ASPECT_COLOR_BIT};
    color_msaa_ = Image(context_, msaa, "face_color_msaa");
  }
  ImageDesc depth{width, height, kDepthFormat,
                  VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT, samples_,
                  VK_IMAGE_ASPECT_DEPTH_BIT};
  depth_ = Image(context_, depth, "face_depth");
}

void FaceRenderer::resize(uint32_t width, uint32_t height, FrameRing& frames) {
  if (width == resolved_.desc().width && height == resolved_.desc().height) return;
  frames.retire(std::move(resolved_));
  frames.retire(std::move(color_msaa_));
  frames.retire(std::move(depth_));
  create_targets(width, height);
}

void FaceRenderer::record(VkCommandBuffer cmd, const FaceFrameInput& input) const {
  motion_.record(cmd, input.mode_weights, input.blend_weights);

  const bool msaa = samples_ != VK_SAMPLE_COUNT_1_BIT;
  // Previous contents are discarded (UNDEFINED); the stage masks order this frame's writes after
  // the previous frame's resolve and the presenter's copy out of the resolved image.
  const VkPipelineStageFlags2 prior = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
  const VkAccessFlags2 color_write = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
  transition_image(cmd, resolved_, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, prior, VK_ACCESS_2_NONE,
                   VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, color_write);
  if (msaa)
    transition_image(cmd, color_msaa_, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, color_write);
  transition_image(cmd, depth_, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                   VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                   VK_ACCESS_2_NONE,
                   VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                   VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT);

  const VkExtent2D extent = resolved_.extent();
  // With MSAA, only the face's conservative screen rectangle is cleared, rasterised and resolved
  // at full sample rate; the rest of the output gets a cheap single-sample clear first.
  VkRect2D area{{0, 0}, extent};
  if (msaa) {
    area = bounds_.screen_rect(input.clip_from_model, extent, input.mode_weights, input.blend_weights);
    const bool whole = area.extent.width == extent.width && area.extent.height == extent.height;
    if (!whole) {
      clear_output(cmd);
      if (area.extent.width == 0 || area.extent.height == 0) return;  // face off screen
      VkMemoryBarrier2 after_clear{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
      after_clear.srcStageMask = after_clear.dstStageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
      after_clear.srcAccessMask = after_clear.dstAccessMask = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
      VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
      dep.memoryBarrierCount = 1;
      dep.pMemoryBarriers = &after_clear;
      vkCmdPipelineBarrier2(cmd, &dep);
    }
  }

  const VkClearColorValue clear = as_clear_value(settings_.clear_color);
  const VkRenderingAttachmentInfo color =
      msaa ? resolving_color_attachment(color_msaa_.view(), resolved_.view(), clear)
           : color_attachment(resolved_.view(), VK_ATTACHMENT_LOAD_OP_CLEAR, clear);
  const VkRenderingAttachmentInfo depth = cleared_depth_attachment(depth_.view());
  begin_rendering(cmd, extent, area, {&color, 1}, &depth);
  const std::array<VkBuffer, 2> buffers{motion_.deformed_positions(), uvs_.get()};
  record_face_draw(cmd, pass_, pass_.pipeline, gpu::FaceParams{input.clip_from_model, input.light}, buffers, indices_,
                   index_count_);
  vkCmdEndRendering(cmd);
}

void FaceRenderer::clear_output(VkCommandBuffer cmd) const {
  const VkExtent2D extent = resolved_.extent();
  begin_color_rendering(cmd, resolved_.view(), extent, {{0, 0}, extent}, VK_ATTACHMENT_LOAD_OP_CLEAR,
                        as_clear_value(settings_.clear_color));
  vkCmdEndRendering(cmd);
}

}  // namespace likeness::engine
