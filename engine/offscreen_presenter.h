#pragma once
// Reads rendered frames back to host memory: one readback buffer per frame in flight, so the
// CPU reads frame n while the GPU renders frame n+1.
#include <array>
#include <cstdint>
#include <vector>

#include "engine/frames.h"
#include "engine/presenter.h"
#include "engine/resources.h"

namespace likeness::engine {

class Context;

struct Pixels {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;  // rows top-down
};

class OffscreenPresenter final : public Presenter {
 public:
  OffscreenPresenter(Context& context, FrameRing& frames, bool read_back = true);

  bool begin_frame(FrameContext& frame) override;
  void record_handoff(FrameContext& frame, const Image& rendered) override;
  std::vector<VkSemaphoreSubmitInfo> submit_waits(const FrameContext&) const override { return {}; }
  std::vector<VkSemaphoreSubmitInfo> submit_signals(const FrameContext&) const override { return {}; }
  void end_frame(FrameContext&) override {}

  // Waits for that frame's fence and copies its pixels out. Call before the slot is reused
  // (i.e. before kFramesInFlight more frames have begun).
  Pixels read(const FrameContext& frame);

 private:
  struct Slot {
    Buffer buffer;
    uint32_t width = 0, height = 0;
    uint64_t frame_number = UINT64_MAX;
  };
  Context& context_;
  FrameRing& frames_;
  bool read_back_;
  std::array<Slot, FrameRing::kFramesInFlight> slots_;
};

}  // namespace likeness::engine
