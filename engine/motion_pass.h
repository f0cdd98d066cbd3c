#pragma once
// The motion-model compute pass: evaluates equation 1 (plus blend shapes) for every vertex on
// the GPU and leaves the result in a buffer the face pass binds as its vertex buffer.
#include <cstdint>
#include <span>

#include "engine/handles.h"
#include "engine/pipeline.h"
#include "engine/motion_model_data.h"
#include "engine/resources.h"

namespace likeness::engine {

class Context;
class Uploader;

class MotionPass {
 public:
  MotionPass(Context& context, Uploader& uploader, const MotionModelData& model);

  // Records: a barrier against the previous frame's vertex reads, the dispatch, and a barrier
  // that makes the deformed positions visible to vertex input (and to transfer, for readback).
  void record(VkCommandBuffer cmd, std::span<const float> mode_weights, std::span<const float> blend_weights) const;

  VkBuffer deformed_positions() const { return deformed_; }  // vec4 per vertex
  uint32_t vertex_count() const { return vertex_count_; }
  uint32_t mode_count() const { return mode_count_; }
  uint32_t blend_shape_count() const { return blend_count_; }

 private:
  uint32_t vertex_count_, mode_count_, blend_count_;
  Buffer base_, fields_, deformed_;
  SingleDescriptorSet descriptors_;
  UniquePipelineLayout layout_;
  UniquePipeline pipeline_;
};

}  // namespace likeness::engine
