#include "engine/camera_view_pass.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>

#include "engine/context.h"
#include "engine/frames.h"
#include "engine/handles.h"
#include "engine/image_transfers.h"
#include "engine/mesh_pipeline.h"
#include "engine/pipeline.h"
#include "engine/rendering_begin.h"
#include "engine/resources.h"
#include "engine/upload.h"
#include "engine/vk_check.h"
#include "shaders/camera_view_frag.spv.h"
#include "shaders/camera_view_shadow_frag.spv.h"
#include "shaders/camera_view_vert.spv.h"

namespace likeness::engine {
namespace {

constexpr VkFormat kFloat4 = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr VkFormat kFloat1 = VK_FORMAT_R32_SFLOAT;
constexpr VkFormat kDepth = VK_FORMAT_D32_SFLOAT;
constexpr uint32_t kCameraTargets = 3;  // lighting, surface, texture

struct CameraViewPush {
  float target_width, target_height;
  float projector_width, projector_height;
  float depth_scale;
  float shadow_tolerance;
  uint32_t mode;
  uint32_t pad;
};

UniqueSampler make_nearest_sampler(Context& context) {
  // The shadow map is read with texelFetch; a nearest sampler keeps R32F legal whatever its filtering support.
  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = info.minFilter = VK_FILTER_NEAREST;
  info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  info.addressModeU = info.addressModeV = info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  VkSampler sampler;
  VK_CHECK(vkCreateSampler(context.device(), &info, nullptr, &sampler));
  context.set_name(sampler, VK_OBJECT_TYPE_SAMPLER, "camera_view_shadow_sampler");
  return UniqueSampler(context.device(), sampler);
}

// The camera view's corners as vertex input; engine/mesh_pipeline.h fixes the rest as the CPU
// path rasterises: one sample at the pixel centre, both windings filled, depth-tested.
UniquePipeline make_pipeline(Context& context, VkPipelineLayout layout, VkShaderModule vert, VkShaderModule frag,
                             VkFormat color_format, uint32_t color_count, const std::string& name) {
  const VkVertexInputBindingDescription binding{0, sizeof(CameraViewCorner), VK_VERTEX_INPUT_RATE_VERTEX};
  const std::array<VkVertexInputAttributeDescription, 6> attributes{{
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(CameraViewCorner, camera_x))},
      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(CameraViewCorner, projector_x))},
      {2, 0, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(CameraViewCorner, shade))},
      {3, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(CameraViewCorner, x))},
      {4, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(CameraViewCorner, u))},
      {5, 0, VK_FORMAT_R32_SFLOAT, uint32_t(offsetof(CameraViewCorner, projector_w))},
  }};
  const MeshPipelineDesc desc{.vertex = vert, .fragment = frag, .layout = layout, .bindings = {&binding, 1},
                              .attributes = attributes, .samples = VK_SAMPLE_COUNT_1_BIT, .color_format = color_format,
                              .color_count = color_count, .depth_format = kDepth};
  return make_mesh_pipeline(context, desc, name);
}

Image color_target(Context& context, uint32_t w, uint32_t h, VkFormat format, VkImageUsageFlags extra,
                   const std::string& name) {
  return Image(context, {w, h, format, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | extra, VK_SAMPLE_COUNT_1_BIT,
                         VK_IMAGE_ASPECT_COLOR_BIT},
               name);
}

Image depth_target(Context& context, uint32_t w, uint32_t h, const std::string& name) {
  return Image(context, {w, h, kDepth, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, VK_SAMPLE_COUNT_1_BIT,
                         VK_IMAGE_ASPECT_DEPTH_BIT},
               name);
}

void to_attachment(VkCommandBuffer cmd, const Image& image, bool is_depth) {
  if (is_depth)
    transition_image(cmd, image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                     VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
  else
    transition_image(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                     VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
}

void draw(VkCommandBuffer cmd, std::span<const VkRenderingAttachmentInfo> colors, const VkRenderingAttachmentInfo& depth,
          VkExtent2D extent, VkPipeline pipeline, VkPipelineLayout layout, VkDescriptorSet set,
          const CameraViewPush& push, VkBuffer vertices, uint32_t vertex_count) {
  begin_rendering(cmd, extent, {{0, 0}, extent}, colors, &depth);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &set, 0, nullptr);
  vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push), &push);
  if (vertex_count > 0) {
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertices, &offset);
    vkCmdDraw(cmd, vertex_count, 1, 0, 0);
  }
  vkCmdEndRendering(cmd);
}

float largest_distance(std::span<const CameraViewCorner> a, std::span<const CameraViewCorner> b) {
  float m = 0;
  for (const auto& c : a) m = std::max({m, c.camera_distance, c.projector_distance});
  for (const auto& c : b) m = std::max({m, c.camera_distance, c.projector_distance});
  return m;
}

void check_scene(const Context& context, const CameraViewScene& s) {
  const uint32_t max_side = context.limits().maxImageDimension2D;
  const auto check = [&](uint32_t w, uint32_t h, const char* what) {
    if (w == 0 || h == 0 || w > max_side || h > max_side)
      throw std::invalid_argument(std::string("camera view: the ") + what + " image is " + std::to_string(w) + "x" +
                                  std::to_string(h) + "; this device renders 1 to " + std::to_string(max_side) +
                                  " per side");
  };
  check(s.camera_width, s.camera_height, "camera");
  check(s.projector_width, s.projector_height, "projector");
  if (s.camera_corners.size() % 3 != 0 || s.projector_corners.size() % 3 != 0)
    throw std::invalid_argument("camera view: corner lists must hold 3 corners per triangle (got " +
                                std::to_string(s.camera_corners.size()) + " and " +
                                std::to_string(s.projector_corners.size()) + ")");
}

}  // namespace

CameraViewImages render_camera_view(Context& context, const CameraViewScene& scene) {
  check_scene(context, scene);
  const uint32_t cw = scene.camera_width, ch = scene.camera_height;
  const uint32_t pw = scene.projector_width, ph = scene.projector_height;

  Uploader uploader(context);
  // A vertex buffer cannot be empty: an empty list draws nothing but still binds one corner.
  const CameraViewCorner none{};
  const auto corners_or_none = [&](std::span<const CameraViewCorner> c) {
    return c.empty() ? std::span<const CameraViewCorner>(&none, 1) : c;
  };
  const Buffer camera_vertices = uploader.make_buffer(std::as_bytes(corners_or_none(scene.camera_corners)),
                                                      VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "camera_view_camera_corners");
  const Buffer projector_vertices =
      uploader.make_buffer(std::as_bytes(corners_or_none(scene.projector_corners)), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                           "camera_view_projector_corners");

  const Image shadow = color_target(context, pw, ph, kFloat1, VK_IMAGE_USAGE_SAMPLED_BIT, "camera_view_shadow");
  const Image shadow_depth = depth_target(context, pw, ph, "camera_view_shadow_depth");
  std::array<Image, kCameraTargets> targets;
  const std::array<const char*, kCameraTargets> target_names{"camera_view_lighting", "camera_view_surface",
                                                             "camera_view_texture"};
  for (uint32_t i = 0; i < kCameraTargets; ++i)
    targets[i] = color_target(context, cw, ch, kFloat4, VK_IMAGE_USAGE_TRANSFER_SRC_BIT, target_names[i]);
  const Image camera_depth = depth_target(context, cw, ch, "camera_view_camera_depth");

  const UniqueSampler sampler = make_nearest_sampler(context);
  const std::array<VkDescriptorSetLayoutBinding, 1> bindings{{
      {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
  }};
  const SingleDescriptorSet descriptors = make_single_descriptor_set(context, bindings, "camera_view");
  write_sampled_image(context, descriptors.set, 0, sampler, shadow.view());

  const UniquePipelineLayout layout =
      make_pipeline_layout(context, descriptors.layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
                           sizeof(CameraViewPush), "camera_view_pipeline_layout");
  const UniqueShaderModule vert = make_shader_module(context, likeness_spirv_camera_view_vert, "camera_view_vert");
  const UniqueShaderModule shadow_frag =
      make_shader_module(context, likeness_spirv_camera_view_shadow_frag, "camera_view_shadow_frag");
  const UniqueShaderModule camera_frag = make_shader_module(context, likeness_spirv_camera_view_frag, "camera_view_frag");
  const UniquePipeline shadow_pipeline =
      make_pipeline(context, layout, vert, shadow_frag, kFloat1, 1, "camera_view_shadow_pipeline");
  const UniquePipeline camera_pipeline =
      make_pipeline(context, layout, vert, camera_frag, kFloat4, kCameraTargets, "camera_view_camera_pipeline");

  const VkDeviceSize bytes = VkDeviceSize(cw) * ch * 4 * sizeof(float);
  std::array<Buffer, kCameraTargets> readback;
  for (uint32_t i = 0; i < kCameraTargets; ++i)
    readback[i] = Buffer(context, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback,
                         std::string(target_names[i]) + "_readback");

  // Depth is distance / (largest distance + margin): in [0, 1), monotonic, the same scale in both draws.
  CameraViewPush push{};
  push.projector_width = float(pw);
  push.projector_height = float(ph);
  push.depth_scale = 1.0f / (largest_distance(scene.camera_corners, scene.projector_corners) * 1.01f + 1.0f);
  push.shadow_tolerance = scene.shadow_tolerance;

  FrameRing frames(context);
  FrameContext& frame = frames.begin();
  const VkCommandBuffer cmd = frame.cmd;
  to_attachment(cmd, shadow, false);
  to_attachment(cmd, shadow_depth, true);
  for (const Image& t : targets) to_attachment(cmd, t, false);
  to_attachment(cmd, camera_depth, true);

  const VkClearColorValue no_surface{{-1.0f, 0.0f, 0.0f, 0.0f}};
  const std::array<VkRenderingAttachmentInfo, 1> shadow_colors{
      color_attachment(shadow.view(), VK_ATTACHMENT_LOAD_OP_CLEAR, no_surface)};
  push.target_width = float(pw);
  push.target_height = float(ph);
  push.mode = 0;
  draw(cmd, shadow_colors, cleared_depth_attachment(shadow_depth.view()), {pw, ph},
       shadow_pipeline, layout, descriptors.set, push, projector_vertices,
       uint32_t(scene.projector_corners.size()));
  transition_image(cmd, shadow, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                   VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                   VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);

  const VkClearColorValue zero{{0.0f, 0.0f, 0.0f, 0.0f}};
  const VkClearColorValue no_triangle{{0.0f, 0.0f, 0.0f, -1.0f}};
  const std::array<VkRenderingAttachmentInfo, kCameraTargets> camera_colors{
      color_attachment(targets[0].view(), VK_ATTACHMENT_LOAD_OP_CLEAR, zero),
      color_attachment(targets[1].view(), VK_ATTACHMENT_LOAD_OP_CLEAR, no_triangle),
      color_attachment(targets[2].view(), VK_ATTACHMENT_LOAD_OP_CLEAR, zero)};
  push.target_width = float(cw);
  push.target_height = float(ch);
  push.mode = 1;
  draw(cmd, camera_colors, cleared_depth_attachment(camera_depth.view()), {cw, ch},
       camera_pipeline, layout, descriptors.set, push, camera_vertices, uint32_t(scene.camera_corners.size()));

  for (uint32_t i = 0; i < kCameraTargets; ++i) read_back_attachment(cmd, targets[i], readback[i]);
  frames.submit();
  frames.wait(frame);

  CameraViewImages out;
  out.width = cw;
  out.height = ch;
  std::array<std::vector<float>*, kCameraTargets> dst{&out.lighting, &out.surface, &out.texture};
  for (uint32_t i = 0; i < kCameraTargets; ++i) {
    readback[i].invalidate_for_read();
    dst[i]->resize(size_t(cw) * ch * 4);
    std::memcpy(dst[i]->data(), readback[i].mapped(), size_t(bytes));
  }
  return out;
}

}  // namespace likeness::engine
