// Exporting a speaking video as `likeness say -o OUT.mp4` does, timed stage by stage, so the
// render and encode shares of the export are known (docs/performance.md). Not Google Benchmark:
// one repetition is a whole 30 s video (tens of seconds), so the program runs each stage a few
// times itself and prints medians of wall and CPU time (the process's, all threads: lavapipe's
// rasteriser threads and x264's count).
//
//   build-release/say_export_bench [--avatar DIR] [--seconds 30] [--repetitions 3]
//                                  [--height 720] [--samples 4] [--fps 30] [--out FILE.mp4]
//
// Stages, each on the same motion track (eSpeak NG text of about --seconds, the committed
// models, as `say` makes it):
//   render   AvatarScene::render_track with a sink that drops the frames (rendering + readback)
//   encode   Mp4Writer alone fed 60 frames rendered beforehand, cyclically, once per track frame
//            (the video's frame count), plus the audio
//   export   render_track feeding Mp4Writer, exactly `say`'s loop
// Without --avatar the bundled photo is built first (dlib detection), as `./run demo` does.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "avatar/capture/shape_model.h"
#include "avatar/common/error.h"
#include "avatar/hmm/model_file.h"
#include "avatar/mesh/mesh.h"
#include "avatar/motion/basis_file.h"
#include "avatar/photo/avatar_package.h"
#include "avatar/photo/build_avatar.h"
#include "avatar/photo/photo_file.h"
#include "avatar/synth/synthesize.h"
#include "avatar/train/model_dir.h"
#include "engine/context.h"
#include "kiosk/app/avatar_scene.h"
#include "kiosk/app/photo_avatar.h"
#include "kiosk/app/utterance.h"
#include "kiosk/media/mp4_writer.h"

namespace likeness {
namespace {
namespace fs = std::filesystem;

// About 12 s of speech at 175 words per minute; repeated to reach the length asked for.
constexpr char kParagraph[] =
    "Welcome to the museum. This gallery shows the first photographs taken from orbit, the suits "
    "the crews wore, and the small tools they carried. Take your time, and ask me about anything "
    "you see.";

struct Times {
  double wall = 0.0, cpu = 0.0;  // seconds
};

double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

Times timed(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = process_cpu_seconds();
  f();
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), process_cpu_seconds() - c0};
}

Times median(std::vector<Times> runs) {
  const auto mid = [&](auto key) {
    std::vector<double> v;
    for (const Times& t : runs) v.push_back(key(t));
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  return {mid([](const Times& t) { return t.wall; }), mid([](const Times& t) { return t.cpu; })};
}

photo::Avatar default_avatar() {
  const photo::Photo photo = photo::load_photo(fs::path(LIKENESS_SOURCE_DIR) / "avatar/photo/default/astronaut.png");
  photo::BuildReport report;
  const auto model = capture::ShapeModel::load();
  const photo::FeaturePoints points = photo::detect_feature_points(photo, *model, "astronaut.png", report);
  const mesh::Mesh prototype = mesh::load_mesh(mesh::prototype_mesh_path());
  const motion::Basis basis = motion::load_basis(train::ModelDir{train::default_model_dir()}.basis());
  return photo::build_avatar(photo, points, prototype, basis, photo::BuildSettings{}, report);
}

struct Options {
  std::string avatar, out;
  double seconds = 30.0;
  int repetitions = 3, fps = 30;
  uint32_t height = 720, samples = 4;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) throw Error("option " + a + " needs a value");
    const std::string v = argv[++i];
    if (a == "--avatar") o.avatar = v;
    else if (a == "--out") o.out = v;
    else if (a == "--seconds") o.seconds = std::stod(v);
    else if (a == "--repetitions") o.repetitions = std::stoi(v);
    else if (a == "--fps") o.fps = std::stoi(v);
    else if (a == "--height") o.height = uint32_t(std::stoul(v));
    else if (a == "--samples") o.samples = uint32_t(std::stoul(v));
    else throw Error("unknown option " + a);
  }
  if (o.repetitions < 1 || o.seconds <= 0 || o.fps < 1 || o.height < 16) throw Error("bad option value");
  return o;
}

int run(const Options& o) {
  const photo::Avatar avatar = o.avatar.empty() ? default_avatar() : photo::load_avatar(o.avatar);
  const train::ModelDir dir{train::default_model_dir()};
  const hmm::ModelSet set = hmm::load_model_set(dir.tied());
  app::UtteranceRequest request;
  const int paragraphs = std::max(1, int(std::lround(o.seconds / 12.0)));
  for (int i = 0; i < paragraphs; ++i) request.text += std::string(i ? " " : "") + kParagraph;
  app::Utterance said;
  const Times speech = timed([&] { said = app::make_utterance(request); });
  synth::SynthesisOptions synthesis;
  synthesis.fps = o.fps;
  synth::MotionTrack track;
  const Times motion = timed([&] { track = synth::synthesize_motion(set, said.timing, synthesis); });

  // `say`'s size rule: the photo's shape at --height lines, even sides.
  app::AvatarView view;
  view.height = o.height + o.height % 2;
  view.width = uint32_t(std::lround(view.height * double(avatar.frame.width) / double(avatar.frame.height)));
  view.width += view.width % 2;
  view.samples = o.samples;
  const app::AvatarAssets assets = app::assets_from_avatar(avatar);
  engine::Context context;
  app::AvatarScene scene(context, assets, view);
  const media::Mp4Format format{view.width, view.height, o.fps, 20, said.audio.sample_rate};
  const fs::path out = o.out.empty() ? fs::temp_directory_path() / "say_export_bench.mp4" : fs::path(o.out);
  std::printf("%.2f s of speech, %d frames at %d fps, %ux%u, %u samples, %s\n", said.timing.duration, track.frames(),
              o.fps, view.width, view.height, scene.renderer().samples(), context.info().name.c_str());
  std::printf("text to speech %.3f s wall (%.3f s CPU here; eSpeak runs in a child), motion %.3f s wall\n",
              speech.wall, speech.cpu, motion.wall);

  std::vector<RgbaImage> sample_frames;
  scene.render_track(track, [&](int i, RgbaImage&& f) {
    if (i % std::max(1, track.frames() / 60) == 0 && sample_frames.size() < 60) sample_frames.push_back(std::move(f));
  });
  std::vector<Times> render, encode, both;
  for (int r = 0; r < o.repetitions; ++r) {
    render.push_back(timed([&] { scene.render_track(track, [](int, RgbaImage&&) {}); }));
    encode.push_back(timed([&] {
      media::Mp4Writer video(out, format);
      video.add_audio(said.audio.samples);
      for (int i = 0; i < track.frames(); ++i) video.add_frame(sample_frames[size_t(i) % sample_frames.size()]);
      video.finish();
    }));
    both.push_back(timed([&] {
      media::Mp4Writer video(out, format);
      video.add_audio(said.audio.samples);
      scene.render_track(track, [&](int, RgbaImage&& f) { video.add_frame(f); });
      video.finish();
    }));
    std::printf("repetition %d: render %.2f s (CPU %.2f), encode %.2f s (CPU %.2f), export %.2f s (CPU %.2f)\n", r + 1,
                render.back().wall, render.back().cpu, encode.back().wall, encode.back().cpu, both.back().wall,
                both.back().cpu);
    std::fflush(stdout);
  }
  const Times mr = median(render), me = median(encode), mb = median(both);
  const double video_seconds = double(track.frames()) / o.fps;
  std::printf("medians of %d: render %.2f s wall, %.2f s CPU | encode %.2f s wall, %.2f s CPU | export %.2f s wall, "
              "%.2f s CPU, %.2f x real time (wall)\n",
              o.repetitions, mr.wall, mr.cpu, me.wall, me.cpu, mb.wall, mb.cpu, video_seconds / mb.wall);
  std::printf("per frame: render %.1f ms, encode %.1f ms, export %.1f ms (wall)\n", 1e3 * mr.wall / track.frames(),
              1e3 * me.wall / track.frames(), 1e3 * mb.wall / track.frames());
  return 0;
}

}  // namespace
}  // namespace likeness

int main(int argc, char** argv) {
  try {
    return likeness::run(likeness::parse(argc, argv));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "say_export_bench: %s\n", e.what());
    return 1;
  }
}
