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
#include "engine/pipeline.h"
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

// engine/mesh_pipeline.h draws into one colour target; the camera view writes three.
UniquePipeline make_pipeline(Context& context, VkPipelineLayout layout, VkShaderModule vert, VkShaderModule frag,
                             std::span<const VkFormat> color_formats, const std::string& name) {
  std::array<VkPipelineShaderStageCreateInfo, 2> stages{};
  stages[0] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = vert;
  stages[0].pName = "main";
  stages[1] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = frag;
  stages[1].pName = "main";

  const VkVertexInputBindingDescription binding{0, sizeof(CameraViewCorner), VK_VERTEX_INPUT_RATE_VERTEX};
  const std::array<VkVertexInputAttributeDescription, 6> attributes{{
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(CameraViewCorner, camera_x))},
      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(CameraViewCorner, projector_x))},
      {2, 0, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(CameraViewCorner, shade))},
      {3, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(CameraViewCorner, x))},
      {4, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(CameraViewCorner, u))},
      {5, 0, VK_FORMAT_R32_SFLOAT, uint32_t(offsetof(CameraViewCorner, projector_w))},
  }};
  VkPipelineVertexInputStateCreateInfo vertex_input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vertex_input.vertexBindingDescriptionCount = 1;
  vertex_input.pVertexBindingDescriptions = &binding;
  vertex_input.vertexAttributeDescriptionCount = uint32_t(attributes.size());
  vertex_input.pVertexAttributeDescriptions = attributes.data();
  VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = VK_CULL_MODE_NONE;  // the CPU rasteriser fills both windings too
  raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  raster.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;  // one sample at the pixel centre, as the CPU path
  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = VK_TRUE;
  depth.depthWriteEnable = VK_TRUE;
  depth.depthCompareOp = VK_COMPARE_OP_LESS;
  std::array<VkPipelineColorBlendAttachmentState, kCameraTargets> blend_attachments{};
  for (auto& b : blend_attachments)
    b.colorWriteMask =
        VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = uint32_t(color_formats.size());
  blend.pAttachments = blend_attachments.data();
  const std::array<VkDynamicState, 2> dynamic_states{VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = uint32_t(dynamic_states.size());
  dynamic.pDynamicStates = dynamic_states.data();
  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.colorAttachmentCount = uint32_t(color_formats.size());
  rendering.pColorAttachmentFormats = color_formats.data();
  rendering.depthAttachmentFormat = kDepth;
  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &rendering};
  info.stageCount = uint32_t(stages.size());
  info.pStages = stages.data();
  info.pVertexInputState = &vertex_input;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &blend;
  info.pDynamicState = &dynamic;
  info.layout = layout;
  VkPipeline pipeline;
  VK_CHECK(vkCreateGraphicsPipelines(context.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
  context.set_name(pipeline, VK_OBJECT_TYPE_PIPELINE, name);
  return UniquePipeline(context.device(), pipeline);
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

VkRenderingAttachmentInfo clear_attachment(const Image& image, VkImageLayout layout, VkClearValue clear) {
  VkRenderingAttachmentInfo a{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  a.imageView = image.view();
  a.imageLayout = layout;
  a.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  a.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  a.clearValue = clear;
  return a;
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
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, extent};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = uint32_t(colors.size());
  rendering.pColorAttachments = colors.data();
  rendering.pDepthAttachment = &depth;
  vkCmdBeginRendering(cmd, &rendering);
  const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, extent};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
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
  const VkDescriptorImageInfo image_info{sampler, shadow.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = descriptors.set;
  write.dstBinding = 0;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  write.pImageInfo = &image_info;
  vkUpdateDescriptorSets(context.device(), 1, &write, 0, nullptr);

  const UniquePipelineLayout layout =
      make_pipeline_layout(context, descriptors.layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
                           sizeof(CameraViewPush), "camera_view_pipeline_layout");
  const UniqueShaderModule vert = make_shader_module(context, likeness_spirv_camera_view_vert, "camera_view_vert");
  const UniqueShaderModule shadow_frag =
      make_shader_module(context, likeness_spirv_camera_view_shadow_frag, "camera_view_shadow_frag");
  const UniqueShaderModule camera_frag = make_shader_module(context, likeness_spirv_camera_view_frag, "camera_view_frag");
  const std::array<VkFormat, 1> shadow_formats{kFloat1};
  const std::array<VkFormat, kCameraTargets> camera_formats{kFloat4, kFloat4, kFloat4};
  const UniquePipeline shadow_pipeline =
      make_pipeline(context, layout, vert, shadow_frag, shadow_formats, "camera_view_shadow_pipeline");
  const UniquePipeline camera_pipeline =
      make_pipeline(context, layout, vert, camera_frag, camera_formats, "camera_view_camera_pipeline");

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

  VkClearValue no_surface{};
  no_surface.color = {{-1.0f, 0.0f, 0.0f, 0.0f}};
  VkClearValue far{};
  far.depthStencil = {1.0f, 0};
  const std::array<VkRenderingAttachmentInfo, 1> shadow_colors{
      clear_attachment(shadow, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, no_surface)};
  push.target_width = float(pw);
  push.target_height = float(ph);
  push.mode = 0;
  draw(cmd, shadow_colors, clear_attachment(shadow_depth, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, far), {pw, ph},
       shadow_pipeline, layout, descriptors.set, push, projector_vertices,
       uint32_t(scene.projector_corners.size()));
  transition_image(cmd, shadow, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                   VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                   VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);

  VkClearValue zero{};
  zero.color = {{0.0f, 0.0f, 0.0f, 0.0f}};
  VkClearValue no_triangle{};
  no_triangle.color = {{0.0f, 0.0f, 0.0f, -1.0f}};
  const std::array<VkRenderingAttachmentInfo, kCameraTargets> camera_colors{
      clear_attachment(targets[0], VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, zero),
      clear_attachment(targets[1], VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, no_triangle),
      clear_attachment(targets[2], VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, zero)};
  push.target_width = float(cw);
  push.target_height = float(ch);
  push.mode = 1;
  draw(cmd, camera_colors, clear_attachment(camera_depth, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, far), {cw, ch},
       camera_pipeline, layout, descriptors.set, push, camera_vertices, uint32_t(scene.camera_corners.size()));

  for (uint32_t i = 0; i < kCameraTargets; ++i) {
    transition_image(cmd, targets[i], VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                     VK_ACCESS_2_TRANSFER_READ_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {cw, ch, 1};
    vkCmdCopyImageToBuffer(cmd, targets[i], VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback[i], 1, &region);
  }
  VkMemoryBarrier2 to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  to_host.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  to_host.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  to_host.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
  to_host.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.memoryBarrierCount = 1;
  dep.pMemoryBarriers = &to_host;
  vkCmdPipelineBarrier2(cmd, &dep);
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
