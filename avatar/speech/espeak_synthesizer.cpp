#include "avatar/speech/espeak_synthesizer.h"

#include <algorithm>
#include <condition_variable>
#include <mutex>

#include "avatar/common/error.h"
#include "avatar/speech/espeak_child_process.h"
#include "avatar/speech/espeak_engine.h"
#include "avatar/speech/espeak_phones.h"
#include "avatar/speech/espeak_text.h"

namespace likeness::speech {
namespace {

constexpr int kMinRate = 80, kMaxRate = 450;  // espeakRATE_MINIMUM, espeakRATE_MAXIMUM

std::string name_of(const std::string& voice) { return "eSpeak NG (voice " + voice + ")"; }

// "eSpeak NG (voice en-us) on "Hello wor…"": errors say which text failed.
std::string describe(const std::string& voice, const std::vector<std::string>& pieces) {
  std::string text;
  for (const std::string& p : pieces) text += p;
  constexpr size_t kShown = 40;
  std::string shown;
  size_t chars = 0;
  for (char c : text) {
    const bool starts_code_point = (static_cast<unsigned char>(c) & 0xC0) != 0x80;
    if (starts_code_point && ++chars > kShown) break;
    shown += (c == '\n' || c == '\r' || c == '\t') ? ' ' : c;
  }
  if (chars > kShown) shown += "\xE2\x80\xA6";
  std::string out = name_of(voice);
  if (!pieces.empty()) out += " on \"" + shown + "\"";
  return out;
}

// The worker's loop: eSpeak started once with the synthesizer's voice and rate, then one answer
// per request, each made in a grandchild forked from that clean state (run_in_child). Two
// reasons: eSpeak's output depends on what it said before in the same process (measured: the
// same sentence 13 to 1,100 samples longer after other sentences), so this keeps every call
// equal to a fresh eSpeak's; and a crash or hang ends only the grandchild, which this worker
// reports as the answer. eSpeak cannot be restarted instead (espeak_Terminate then
// espeak_Initialize hung, measured). A voice that fails to start is the answer to every request
// (the parent's first request is the constructor's check, which then throws).
void serve_espeak(WorkerChannel& channel, const EspeakOptions& options) {
  std::string failure;
  try {
    start_espeak(options.voice, options.words_per_minute);
  } catch (const std::exception& e) {
    failure = e.what();
  }
  while (const std::optional<std::string> request = channel.next()) {
    std::string bytes;
    try {
      if (!failure.empty()) throw Error(failure);
      const std::vector<std::string> pieces = decode_espeak_request(*request);
      if (pieces.empty()) {
        bytes = encode_espeak_answer({});
      } else {
        bytes = run_in_child(
            [&pieces](int fd) {
              std::string answer;
              try {
                answer = encode_espeak_answer(speak_pieces(pieces));
              } catch (const std::exception& e) {
                answer = encode_espeak_error(e.what());
              }
              if (!write_all(fd, answer)) throw Error("cannot write the answer");
            },
            ChildLimits{options.timeout}, describe(options.voice, pieces));
      }
    } catch (const std::exception& e) {
      bytes = encode_espeak_error(e.what());
    }
    if (!channel.answer(bytes)) return;
  }
}

std::string plural(size_t n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

struct EspeakSynthesizer::Worker {
  std::unique_ptr<ChildWorker> process;
  int calls = 0;
};

struct EspeakSynthesizer::Workers {
  std::mutex mutex;
  std::condition_variable returned;  // a worker came back or a place was freed
  std::vector<Worker> idle;  // each serves one call at a time; a busy one is out of this list
  int live = 0;              // idle + busy + being started: never more than max_workers
  int peak = 0;

  // One worker ended (or never started): its place goes to a waiting caller.
  void free_place() {
    {
      const std::lock_guard lock(mutex);
      --live;
    }
    returned.notify_one();
  }
};

// A worker borrowed for one call. However the call ends (an answer, an eSpeak error, a dead or
// hung worker, any exception on the way), the worker either goes back to the idle ones (keep) or
// is ended and its place freed (the destructor): a place lost would leave every later caller
// waiting for a worker that never comes.
class EspeakSynthesizer::Lease {
 public:
  // An idle worker, a new one while fewer than max_workers live, or the next one to come back.
  explicit Lease(const EspeakSynthesizer& owner) {
    Workers& pool = *owner.workers_;
    {
      std::unique_lock lock(pool.mutex);
      for (;;) {
        while (!pool.idle.empty() && !worker_.process) {
          worker_ = std::move(pool.idle.back());
          pool.idle.pop_back();
          if (worker_.process->ended_while_idle()) {  // killed from outside: not this text's fault
            worker_ = {};
            --pool.live;
            pool.returned.notify_one();  // the place is free for whoever waits
          }
        }
        if (worker_.process) {
          pool_ = owner.workers_;
          return;
        }
        if (pool.live < owner.options_.max_workers) break;
        pool.returned.wait(lock);
      }
      pool.peak = std::max(pool.peak, ++pool.live);
    }
    // Started outside the lock (a fork and eSpeak's start) so that returning calls are not held
    // up. The worker's own deadline is a backstop: it times out its grandchild itself and says so.
    try {
      const EspeakOptions& o = owner.options_;
      worker_.process = std::make_unique<ChildWorker>(
          [o](WorkerChannel& channel) { serve_espeak(channel, o); }, ChildLimits{o.timeout + std::chrono::seconds(5)},
          name_of(o.voice) + ": the worker process");
    } catch (...) {
      pool.free_place();
      throw;
    }
    pool_ = owner.workers_;
  }
  ~Lease() {
    if (!pool_) return;
    worker_ = {};  // its destructor ends the child (outside the lock)
    pool_->free_place();
  }
  Lease(const Lease&) = delete;
  Lease& operator=(const Lease&) = delete;

  ChildWorker& process() { return *worker_.process; }
  bool fresh() const { return worker_.calls == 0; }

  // Back to the idle ones, or ended (by the destructor) after calls_per_worker calls.
  void keep(int calls_per_worker) {
    if (++worker_.calls >= calls_per_worker) return;
    {
      const std::lock_guard lock(pool_->mutex);
      pool_->idle.push_back(std::move(worker_));  // a throw here leaves it to the destructor
    }
    const std::shared_ptr<Workers> pool = std::move(pool_);
    pool->returned.notify_one();
  }

 private:
  std::shared_ptr<Workers> pool_;  // set while this lease holds a place
  Worker worker_;
};

int EspeakSynthesizer::peak_workers() const {
  if (!workers_) return 0;
  const std::lock_guard lock(workers_->mutex);
  return workers_->peak;
}

std::vector<EspeakPiece> EspeakSynthesizer::speak(const std::vector<std::string>& pieces) const {
  if (!workers_) throw Error(name_of(options_.voice) + ": this EspeakSynthesizer was moved from");
  const std::string request = encode_espeak_request(pieces);
  const std::string what = describe(options_.voice, pieces) + ": the worker process";
  for (int attempt = 0;; ++attempt) {
    Lease lease(*this);
    const bool fresh = lease.fresh();
    std::string answer;
    try {
      answer = lease.process().call(request, what);
    } catch (const ChildEnded&) {
      // eSpeak runs in the grandchild, so a worker that ended without answering was not ended by
      // this text: killed from outside just before the call (a dying process is seen only once
      // it can be reaped, measured: 8 of 20 calls right after a kill). One more try on a new one
      // (this lease ends the dead one).
      if (attempt == 0 && !fresh) continue;
      throw;
    }
    // A worker that hung or failed threw above and is ended by its lease. An error from eSpeak
    // in the grandchild leaves the worker as it was, except on a fresh worker's first answer,
    // which may be its own failed start (then it is ended too).
    std::vector<EspeakPiece> result;
    try {
      result = decode_espeak_answer(answer);
    } catch (const Error&) {
      if (!fresh) lease.keep(options_.calls_per_worker);
      throw;
    }
    lease.keep(options_.calls_per_worker);
    return result;
  }
}

EspeakSynthesizer::EspeakSynthesizer(EspeakOptions options) : options_(std::move(options)) {
  if (options_.words_per_minute < kMinRate || options_.words_per_minute > kMaxRate)
    throw Error("eSpeak NG rate " + std::to_string(options_.words_per_minute) + " words per minute is outside " +
                std::to_string(kMinRate) + " to " + std::to_string(kMaxRate));
  const bool bad_voice = options_.voice.empty() || options_.voice.size() > 64 ||
                         std::any_of(options_.voice.begin(), options_.voice.end(), [](char c) {
                           return static_cast<unsigned char>(c) <= ' ' || c == 0x7F;
                         });
  if (bad_voice) throw Error("eSpeak NG voice name '" + options_.voice + "' is not a voice name");
  if (options_.timeout.count() <= 0) throw Error("eSpeak NG timeout must be positive");
  if (options_.calls_per_worker < 1) throw Error("eSpeak NG calls per worker must be at least 1");
  if (options_.max_workers < 1) throw Error("eSpeak NG max workers must be at least 1");
  workers_ = std::make_shared<Workers>();
  speak({});  // starts the first worker: an unknown voice or a missing eSpeak fails here
}

SynthesizedSpeech EspeakSynthesizer::synthesize(std::string_view text) const {
  const CleanText clean = clean_text(text);
  if (clean.characters > kMaxCharacters)
    throw Error("text to speak has " + std::to_string(clean.characters) + " characters; EspeakSynthesizer takes at most " +
                std::to_string(kMaxCharacters) + " per call (split it)");
  SynthesizedSpeech speech;
  if (clean.invalid_sequences > 0)
    speech.warnings.push_back(plural(clean.invalid_sequences, "invalid UTF-8 sequence", "invalid UTF-8 sequences") +
                              " replaced by spaces");
  if (clean.control_characters > 0)
    speech.warnings.push_back(plural(clean.control_characters, "control character", "control characters") +
                              " replaced by spaces");
  if (is_blank(clean.text)) return speech;

  TimedAudio timed = build_timed_audio(speak(split_sentences(clean.text, kPieceCharacters)), options_.timing);
  speech.audio = std::move(timed.audio);
  speech.timing = std::move(timed.timing);
  if (!timed.unknown_phonemes.empty()) {
    std::string names;
    size_t total = 0;
    for (const auto& [name, count] : timed.unknown_phonemes) {
      names += (names.empty() ? "'" : ", '") + name + "' (" + std::to_string(count) + ")";
      total += count;
    }
    speech.warnings.push_back(plural(total, "eSpeak phoneme", "eSpeak phonemes") + " not in the CMU table, shown as " +
                              std::string(kUnknownEspeakPhoneFallback) + " or SIL: " + names);
  }
  if (timed.unstressed_fallbacks > 0)
    speech.warnings.push_back(plural(timed.unstressed_fallbacks, "vowel", "vowels") +
                              " without a stress mark from espeak_TextToPhonemes, marked unstressed");
  return speech;
}

}  // namespace likeness::speech
