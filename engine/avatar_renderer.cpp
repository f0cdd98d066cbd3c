#include "engine/avatar_renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/context.h"
#include "engine/frames.h"
#include "engine/image_transfers.h"
#include "engine/mesh_pipeline.h"
#include "engine/rendering_begin.h"
#include "engine/vk_check.h"
#include "shaders/face_frag.spv.h"
#include "shaders/warp_face_space_vert.spv.h"
#include "shared/face_params.h"

namespace likeness::engine {

namespace {

const MotionModelData& checked_model(const AvatarDesc& desc) {
  if (!desc.model) throw std::invalid_argument("the avatar has no motion model (face surface)");
  validate_motion_model(*desc.model);
  return *desc.model;
}

// Per vertex: the rest surface's model x, y and the 2x2 Jacobian of its texture coordinates
// with respect to model x, y (averaged over the vertex's triangles, each an affine map from its
// corners' x, y to their uvs). Triangles seen edge-on along z (no area in x, y) carry no map.
std::vector<float> rest_surface_lookup(const MotionModelData& model, const FaceMeshData& mesh) {
  const size_t n = model.vertex_count;
  std::vector<double> sum(4 * n, 0.0), weight(n, 0.0);
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t i[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    const auto x = [&](int k) { return double(model.base_xyz[3 * i[k]]); };
    const auto y = [&](int k) { return double(model.base_xyz[3 * i[k] + 1]); };
    const auto u = [&](int k) { return double(mesh.uvs[2 * i[k]]); };
    const auto v = [&](int k) { return double(mesh.uvs[2 * i[k] + 1]); };
    const double ax = x(1) - x(0), ay = y(1) - y(0), bx = x(2) - x(0), by = y(2) - y(0);
    const double det = ax * by - ay * bx;
    if (std::abs(det) < 1e-12) continue;
    const double au = u(1) - u(0), av = v(1) - v(0), bu = u(2) - u(0), bv = v(2) - v(0);
    // [du/dx du/dy; dv/dx dv/dy] = [au bu; av bv] * inverse([ax bx; ay by]).
    const double j[4] = {(au * by - bu * ay) / det, (av * by - bv * ay) / det,    // d/dx (u, v)
                         (bu * ax - au * bx) / det, (bv * ax - av * bx) / det};   // d/dy (u, v)
    const double w = std::abs(det);
    for (uint32_t k : i) {
      for (int c = 0; c < 4; ++c) sum[4 * k + size_t(c)] += w * j[c];
      weight[k] += w;
    }
  }
  std::vector<float> out(6 * n, 0.0f);
  for (size_t k = 0; k < n; ++k) {
    out[6 * k] = model.base_xyz[3 * k];
    out[6 * k + 1] = model.base_xyz[3 * k + 1];
    if (weight[k] > 0)
      for (int c = 0; c < 4; ++c) out[6 * k + 2 + size_t(c)] = float(sum[4 * k + size_t(c)] / weight[k]);
  }
  return out;
}

// Eyeballs and teeth are off the face mesh, so the face pass's per-vertex lookup has nothing to
// say about them. They are drawn through one affine map from model x, y to the rest surface's uv,
// least-squares fitted to the rest face vertices within `reach` of `centre` (grown until at least
// six vertices span an area): the map those surrounding vertices define, so what shows through an
// opening meets its rim where the face itself is drawn. An affine map, not the per-triangle
// barycentric one, because the points to map lie inside the openings, where no triangle is; and
// it is linear, so it is one matrix the existing passes take as their clip-from-model.
std::array<double, 6> fit_uv_map(const MotionModelData& model, const FaceMeshData& mesh, glm::vec2 centre,
                                 double reach) {
  const size_t n = model.vertex_count;
  for (int attempt = 0; attempt < 40; ++attempt, reach *= 1.5) {
    double ata[3][3] = {}, atu[3] = {}, atv[3] = {};
    size_t used = 0;
    for (size_t k = 0; k < n; ++k) {
      const double x = model.base_xyz[3 * k], y = model.base_xyz[3 * k + 1];
      if (std::hypot(x - centre.x, y - centre.y) > reach) continue;
      const double row[3] = {x - centre.x, y - centre.y, 1.0};  // centred: a well-conditioned system
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) ata[r][c] += row[r] * row[c];
        atu[r] += row[r] * mesh.uvs[2 * k];
        atv[r] += row[r] * mesh.uvs[2 * k + 1];
      }
      ++used;
    }
    if (used < 6) continue;
    // Cramer's rule on the 3x3 normal equations.
    const auto det3 = [](const double m[3][3]) {
      return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
             m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    };
    const double d = det3(ata);
    if (!(std::abs(d) > 1e-18)) continue;
    const auto solve = [&](const double rhs[3], double out[3]) {
      for (int c = 0; c < 3; ++c) {
        double m[3][3];
        for (int r = 0; r < 3; ++r)
          for (int j = 0; j < 3; ++j) m[r][j] = j == c ? rhs[r] : ata[r][j];
        out[c] = det3(m) / d;
      }
    };
    double pu[3], pv[3];
    solve(atu, pu);
    solve(atv, pv);
    // Back from centred coordinates: u = pu0 (x - cx) + pu1 (y - cy) + pu2.
    return {pu[0], pu[1], pu[2] - pu[0] * centre.x - pu[1] * centre.y,
            pv[0], pv[1], pv[2] - pv[0] * centre.x - pv[1] * centre.y};
  }
  throw std::invalid_argument("the face mesh's rest vertices do not span an area to map the eyes and mouth into face space");
}

// The motion pass's dispatch for this frame. The mouth pass reads the deformed positions in its
// vertex shader (not as vertex input, which MotionPass's own barriers cover): when it draws, order
// last frame's reads before this frame's dispatch, and this dispatch before this frame's reads.
void record_motion(VkCommandBuffer cmd, const MotionPass& motion, bool mouth_reads, const AvatarFrameInput& input) {
  const VkBuffer deformed = motion.deformed_positions();
  if (mouth_reads)
    buffer_barrier(cmd, deformed, VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT, VK_ACCESS_2_NONE,
                   VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  motion.record(cmd, input.mode_weights, input.blend_weights);
  if (mouth_reads)
    buffer_barrier(cmd, deformed, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                   VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
}

}  // namespace

AvatarRenderer::AvatarRenderer(Context& context, const AvatarDesc& desc, const RenderSettings& settings)
    : context_(context),
      settings_(settings),
      framing_(desc.framing),
      samples_(pick_sample_count(settings.samples, context.info().color_depth_sample_counts)),
      uploader_(context),
      motion_(context, uploader_, checked_model(desc)),
      bounds_(*desc.model),
      eyes_(context, uploader_, desc.eyes, samples_, kColorFormat, kDepthFormat),
      mouth_(context, uploader_, desc.mouth, *desc.model, motion_.deformed_positions(), samples_, kColorFormat,
             kDepthFormat),
      composite_(context, uploader_, desc.background.width, desc.background.height, desc.background.rgba,
                 kColorFormat),
      post_aa_(desc.post_aa) {
  if (post_aa_ != PostAntiAliasing::None) fxaa_.emplace(context, kColorFormat);
  validate_face_mesh(desc.mesh, *desc.model);
  validate_texture(desc.face_texture, context.limits().maxImageDimension2D, "face texture");
  (void)frame_camera(framing_, {1, 1});  // validates the framing before anything else is built

  if (eyes_.eye_count() > 0) {
    extra_lo_ = eyes_.lo(), extra_hi_ = eyes_.hi();
    has_extra_ = true;
  }
  if (!mouth_.empty()) {
    extra_lo_ = has_extra_ ? glm::min(extra_lo_, mouth_.lo()) : mouth_.lo();
    extra_hi_ = has_extra_ ? glm::max(extra_hi_, mouth_.hi()) : mouth_.hi();
    has_extra_ = true;
  }

  uvs_ = uploader_.make_buffer(std::as_bytes(std::span(desc.mesh.uvs)), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "avatar_face_uvs");
  indices_ = uploader_.make_buffer(std::as_bytes(std::span(desc.mesh.indices)), VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                                   "avatar_face_indices");
  index_count_ = static_cast<uint32_t>(desc.mesh.indices.size());
  albedo_ = uploader_.make_texture_rgba8(desc.face_texture.width, desc.face_texture.height, desc.face_texture.rgba,
                                         "avatar_face_albedo");
  sampler_ = make_linear_sampler(context, "avatar_face_sampler");
  create_face_pipeline();
  rest_lookup_ = rest_surface_lookup(*desc.model, desc.mesh);
  for (size_t e = 0; e < eyes_.eye_count(); ++e)
    eye_uv_maps_.push_back(fit_uv_map(*desc.model, desc.mesh, glm::vec2(eyes_.centre(e)), 2.0 * eyes_.radius(e)));
  if (!mouth_.empty()) {
    const glm::vec2 lo(mouth_.lo()), hi(mouth_.hi());
    mouth_uv_map_ = fit_uv_map(*desc.model, desc.mesh, 0.5f * (lo + hi), 0.75 * double(glm::length(hi - lo)));
  }
  create_targets(settings.width, settings.height);
  resize_post(settings.width, settings.height, nullptr);
  composite_.bind_layer(layer_, nullptr);
}

void AvatarRenderer::create_face_pipeline() {
  face_ = make_face_pass(context_, sampler_, albedo_.view(), samples_, kColorFormat, kDepthFormat, "avatar_face");
}

void AvatarRenderer::create_face_space(uint32_t size) {
  check_size(size, size);
  if (!rest_lookup_buffer_.get())
    rest_lookup_buffer_ = uploader_.make_buffer(std::as_bytes(std::span(rest_lookup_)), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                                "avatar_face_space_lookup");
  face_space_ = Image(context_,
                      {size, size, kColorFormat,
                       VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                       VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_COLOR_BIT},
                      "avatar_face_space");
  face_space_depth_ = Image(context_,
                            {size, size, kDepthFormat,
                             VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT,
                             VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_DEPTH_BIT},
                            "avatar_face_space_depth");
  if (face_space_pipeline_) return;
  eyes_.create_face_space_pipeline();
  mouth_.create_face_space_pipeline();
  const UniqueShaderModule vert = make_shader_module(context_, likeness_spirv_warp_face_space_vert, "warp_face_space_vert");
  const UniqueShaderModule frag = make_shader_module(context_, likeness_spirv_face_frag, "face_frag");
  const std::array<VkVertexInputBindingDescription, 3> bindings{{
      {0, 16, VK_VERTEX_INPUT_RATE_VERTEX},  // deformed positions (compute output)
      {1, 8, VK_VERTEX_INPUT_RATE_VERTEX},   // texture coordinates
      {2, 24, VK_VERTEX_INPUT_RATE_VERTEX},  // rest x, y and the uv Jacobian
  }};
  const std::array<VkVertexInputAttributeDescription, 4> attributes{{
      {0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 0},
      {1, 1, VK_FORMAT_R32G32_SFLOAT, 0},
      {2, 2, VK_FORMAT_R32G32_SFLOAT, 0},
      {3, 2, VK_FORMAT_R32G32B32A32_SFLOAT, 8},
  }};
  const MeshPipelineDesc desc{.vertex = vert, .fragment = frag, .layout = face_.layout, .bindings = bindings,
                              .attributes = attributes, .samples = VK_SAMPLE_COUNT_1_BIT, .color_format = kColorFormat,
                              .depth_format = kDepthFormat};
  face_space_pipeline_ = make_mesh_pipeline(context_, desc, "avatar_face_space_pipeline");
}

void AvatarRenderer::record_face_space(VkCommandBuffer cmd, const AvatarFrameInput& input) const {
  if (!face_space_pipeline_) throw std::logic_error("record_face_space before create_face_space");
  record_motion(cmd, motion_, !mouth_.empty(), input);
  const VkPipelineStageFlags2 color_out = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  const VkPipelineStageFlags2 depth_stages =
      VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
  // Previous contents are discarded; the source stages order this after last frame's sampling.
  transition_image(cmd, face_space_, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | color_out,
                   VK_ACCESS_2_NONE, color_out, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
  transition_image(cmd, face_space_depth_, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, depth_stages, VK_ACCESS_2_NONE, depth_stages,
                   VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT);
  const VkExtent2D extent = face_space_.extent();
  const VkRenderingAttachmentInfo color =
      color_attachment(face_space_.view(), VK_ATTACHMENT_LOAD_OP_CLEAR, {{0.0f, 0.0f, 0.0f, 1.0f}});  // no light where no face is
  const VkRenderingAttachmentInfo depth = cleared_depth_attachment(face_space_depth_.view());
  begin_rendering(cmd, extent, {{0, 0}, extent}, {&color, 1}, &depth);
  // Behind the face, as in record(): the shared depth buffer lets them show only through the openings.
  std::vector<glm::mat4> eyes_clip(eye_uv_maps_.size());
  for (size_t e = 0; e < eye_uv_maps_.size(); ++e) eyes_clip[e] = face_space_clip(eye_uv_maps_[e]);
  eyes_.record_face_space(cmd, eyes_clip, input.gaze);
  mouth_.record_face_space(cmd, face_space_clip(mouth_uv_map_));
  const std::array<VkBuffer, 3> buffers{motion_.deformed_positions(), uvs_.get(), rest_lookup_buffer_.get()};
  record_face_draw(cmd, face_, face_space_pipeline_, gpu::FaceParams{camera_.clip_from_model, input.light}, buffers,
                   indices_, index_count_);
  vkCmdEndRendering(cmd);
  transition_image(cmd, face_space_, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, color_out, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                   VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
}

glm::mat4 AvatarRenderer::face_space_clip(const std::array<double, 6>& m) const {
  // Clip x, y = 2 uv - 1 (as shaders/warp_face_space.vert); z and w as the face camera's, so the
  // depth test orders these against the face exactly as in the ordinary frame.
  glm::mat4 clip = camera_.clip_from_model;  // glm: clip[column][row]
  for (int c = 0; c < 4; ++c) clip[c][0] = clip[c][1] = 0.0f;
  clip[0][0] = float(2.0 * m[0]), clip[1][0] = float(2.0 * m[1]), clip[3][0] = float(2.0 * m[2] - 1.0);
  clip[0][1] = float(2.0 * m[3]), clip[1][1] = float(2.0 * m[4]), clip[3][1] = float(2.0 * m[5] - 1.0);
  return clip;
}

void AvatarRenderer::check_size(uint32_t width, uint32_t height) const {
  if (width == 0 || height == 0 || width > context_.limits().maxImageDimension2D ||
      height > context_.limits().maxImageDimension2D)
    throw std::invalid_argument("render size " + std::to_string(width) + "x" + std::to_string(height) +
                                " is outside what the device supports");
}

void AvatarRenderer::create_targets(uint32_t width, uint32_t height) {
  check_size(width, height);
  const VkImageUsageFlags attachment = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  layer_ = Image(context_,
                 {width, height, kColorFormat, attachment | VK_IMAGE_USAGE_SAMPLED_BIT, VK_SAMPLE_COUNT_1_BIT,
                  VK_IMAGE_ASPECT_COLOR_BIT},
                 "avatar_face_layer");
  output_ = Image(context_,
                  {width, height, kColorFormat,
                   attachment | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, VK_SAMPLE_COUNT_1_BIT,
                   VK_IMAGE_ASPECT_COLOR_BIT},
                  "avatar_output");
  if (samples_ != VK_SAMPLE_COUNT_1_BIT)
    color_msaa_ = Image(context_,
                        {width, height, kColorFormat, attachment | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT, samples_,
                         VK_IMAGE_ASPECT_COLOR_BIT},
                        "avatar_color_msaa");
  depth_ = Image(context_,
                 {width, height, kDepthFormat,
                  VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT, samples_,
                  VK_IMAGE_ASPECT_DEPTH_BIT},
                 "avatar_depth");
  background_ = Image(context_,
                      {width, height, kColorFormat, attachment | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                       VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_COLOR_BIT},
                      "avatar_background");
  background_ready_ = false;
  camera_ = frame_camera(framing_, {width, height});
}

void AvatarRenderer::resize_post(uint32_t width, uint32_t height, FrameRing* frames) {
  if (fxaa_) fxaa_->resize(width, height, frames);
}

void AvatarRenderer::resize(uint32_t width, uint32_t height, FrameRing& frames) {
  if (width == output_.desc().width && height == output_.desc().height) return;
  check_size(width, height);  // before anything is retired, so a bad size leaves this usable
  frames.retire(std::move(layer_));
  frames.retire(std::move(output_));
  frames.retire(std::move(color_msaa_));
  frames.retire(std::move(depth_));
  frames.retire(std::move(background_));
  create_targets(width, height);
  resize_post(width, height, &frames);
  composite_.bind_layer(layer_, &frames);
}

float AvatarRenderer::motion_reach(std::span<const float> mode_weights, std::span<const float> blend_weights) const {
  // The largest distance any vertex can move for these weights.
  const uint32_t modes = motion_.mode_count();
  float grow = 0.0f;
  for (size_t k = 0; k < mode_weights.size() && k < modes; ++k)
    grow += std::abs(mode_weights[k]) * bounds_.max_field_length(uint32_t(k));
  for (size_t b = 0; b < blend_weights.size() && b < motion_.blend_shape_count(); ++b)
    grow += std::abs(blend_weights[b]) * bounds_.max_field_length(uint32_t(modes + b));
  return grow;
}

VkRect2D AvatarRenderer::layer_rect(std::span<const float> mode_weights, std::span<const float> blend_weights) const {
  // The face's box plus the eyes' and mouth's, grown by the largest distance any vertex can move
  // for these weights (the mouth's vertices move by at most max_weight times that).
  const float grow = motion_reach(mode_weights, blend_weights);
  glm::vec3 lo = bounds_.lo() - glm::vec3(grow), hi = bounds_.hi() + glm::vec3(grow);
  if (has_extra_) {
    const float carried = grow * std::max(1.0f, mouth_.max_weight());
    lo = glm::min(lo, extra_lo_ - glm::vec3(carried));
    hi = glm::max(hi, extra_hi_ + glm::vec3(carried));
  }
  return screen_rect(lo, hi);
}

VkRect2D AvatarRenderer::features_rect(std::span<const float> mode_weights, std::span<const float> blend_weights) const {
  if (!has_extra_) return {{0, 0}, {0, 0}};
  // The eyes and the mouth interior, and the lids and lips around them, which move with the
  // face's fields: grown as layer_rect grows them.
  const float carried = motion_reach(mode_weights, blend_weights) * std::max(1.0f, mouth_.max_weight());
  return screen_rect(extra_lo_ - glm::vec3(carried), extra_hi_ + glm::vec3(carried));
}

VkRect2D AvatarRenderer::screen_rect(const glm::vec3& lo, const glm::vec3& hi) const {
  const VkExtent2D extent = output_.extent();
  const glm::mat4& m = camera_.clip_from_model;
  float x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p((corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y, (corner & 4) ? hi.z : lo.z);
    const glm::vec4 clip = m * glm::vec4(p, 1.0f);  // orthographic: w = 1
    const float sx = (clip.x * 0.5f + 0.5f) * float(extent.width);
    const float sy = (clip.y * 0.5f + 0.5f) * float(extent.height);
    x0 = std::min(x0, sx), x1 = std::max(x1, sx), y0 = std::min(y0, sy), y1 = std::max(y1, sy);
  }
  const float margin = 2.0f;  // MSAA edge samples
  const auto clamp_to = [](float v, uint32_t size) { return static_cast<int32_t>(std::clamp(v, 0.0f, float(size))); };
  const int32_t left = clamp_to(std::floor(x0) - margin, extent.width);
  const int32_t top = clamp_to(std::floor(y0) - margin, extent.height);
  const int32_t right = clamp_to(std::ceil(x1) + margin, extent.width);
  const int32_t bottom = clamp_to(std::ceil(y1) + margin, extent.height);
  if (right <= left || bottom <= top) return {{0, 0}, {0, 0}};
  return {{left, top}, {uint32_t(right - left), uint32_t(bottom - top)}};
}

void AvatarRenderer::record_face(VkCommandBuffer cmd, const AvatarFrameInput& input) const {
  const std::array<VkBuffer, 2> buffers{motion_.deformed_positions(), uvs_.get()};
  record_face_draw(cmd, face_, face_.pipeline, gpu::FaceParams{camera_.clip_from_model, input.light}, buffers, indices_,
                   index_count_);
}

void AvatarRenderer::record(VkCommandBuffer cmd, const AvatarFrameInput& input) const {
  const VkRect2D area = record_composited(cmd, input);
  // Only the face's rectangle has hard edges: the photo around it is smooth already.
  if (post_aa_ == PostAntiAliasing::Fxaa) fxaa_->record(cmd, output_, area);
  if (post_aa_ == PostAntiAliasing::FxaaFeatures && area.extent.width > 0)
    fxaa_->record(cmd, output_, features_rect(input.mode_weights, input.blend_weights));
}

VkRect2D AvatarRenderer::record_composited(VkCommandBuffer cmd, const AvatarFrameInput& input) const {
  record_motion(cmd, motion_, !mouth_.empty(), input);

  const bool msaa = samples_ != VK_SAMPLE_COUNT_1_BIT;
  const VkPipelineStageFlags2 color_out = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  const VkAccessFlags2 color_write = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
  const VkAccessFlags2 color_rw = color_write | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT;
  const VkPipelineStageFlags2 depth_stages =
      VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
  const VkExtent2D extent = output_.extent();
  const VkRect2D whole{{0, 0}, extent};

  // The framed photo changes only with the output size: rendered once, then copied each frame
  // (a full-frame textured pass costs more than the rest of the frame on a CPU rasteriser).
  if (!background_ready_) {
    transition_image(cmd, background_, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, color_out, VK_ACCESS_2_NONE, color_out, color_write);
    begin_color_rendering(cmd, background_.view(), extent, whole, VK_ATTACHMENT_LOAD_OP_DONT_CARE);
    composite_.record_background(cmd, camera_.photo_uv_from_ndc, settings_.clear_color);
    vkCmdEndRendering(cmd);
    transition_image(cmd, background_, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, color_out, color_write, VK_PIPELINE_STAGE_2_COPY_BIT,
                     VK_ACCESS_2_TRANSFER_READ_BIT);
    background_ready_ = true;
  }
  // Output = background. The source stages order this after the presenter's copy out of the
  // previous frame's output.
  transition_image(cmd, output_, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, color_out | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                   VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  copy_image_rect(cmd, background_, output_, whole);
  transition_image(cmd, output_, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                   VK_ACCESS_2_TRANSFER_WRITE_BIT, color_out, color_rw);

  const VkRect2D area = layer_rect(input.mode_weights, input.blend_weights);
  if (area.extent.width == 0 || area.extent.height == 0) return area;  // avatar off screen: the photo alone

  // Previous contents are discarded (UNDEFINED); the source stages order this frame's writes
  // after the previous frame's reads of the layer.
  if (msaa) {
    transition_image(cmd, layer_, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | color_out,
                     VK_ACCESS_2_NONE, color_out, color_write);
    transition_image(cmd, color_msaa_, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, color_out, VK_ACCESS_2_NONE, color_out, color_write);
  }
  transition_image(cmd, depth_, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, depth_stages, VK_ACCESS_2_NONE, depth_stages,
                   VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT);

  // Eyeballs, mouth interior and face share one depth buffer: what the face covers hides them.
  // MSAA: into the multisampled target (cleared to coverage 0), resolved into the layer.
  // Single-sampled: straight onto the output, over the photo already there.
  const VkRenderingAttachmentInfo color =
      msaa ? resolving_color_attachment(color_msaa_.view(), layer_.view(), {{0.0f, 0.0f, 0.0f, 0.0f}})
           : color_attachment(output_.view(), VK_ATTACHMENT_LOAD_OP_LOAD);
  const VkRenderingAttachmentInfo depth = cleared_depth_attachment(depth_.view());
  begin_rendering(cmd, extent, area, {&color, 1}, &depth);
  eyes_.record(cmd, camera_.clip_from_model, input.gaze);
  mouth_.record(cmd, camera_.clip_from_model);
  record_face(cmd, input);
  vkCmdEndRendering(cmd);
  if (!msaa) return area;

  // The layer over the photo, inside the rectangle only (premultiplied "over" blending).
  transition_image(cmd, layer_, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, color_out, color_write,
                   VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  begin_color_rendering(cmd, output_.view(), extent, area, VK_ATTACHMENT_LOAD_OP_LOAD);
  composite_.record_over(cmd);
  vkCmdEndRendering(cmd);
  return area;
}

}  // namespace likeness::engine
