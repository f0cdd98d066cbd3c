#include "avatar/speech/espeak_engine.h"

#include <espeak-ng/speak_lib.h>

#include <cstring>

#include "avatar/common/error.h"

namespace likeness::speech {
namespace {

// The piece being synthesised. eSpeak's callback takes no context of its own (user_data rides
// on events, and an audio block may come with none), and eSpeak is one per process anyway.
EspeakPiece* g_piece = nullptr;

int on_synth(short* wav, int count, espeak_EVENT* events) {
  if (!g_piece) return 1;
  for (espeak_EVENT* e = events; e && e->type != espeakEVENT_LIST_TERMINATED; ++e) {
    if (e->type != espeakEVENT_PHONEME) continue;
    // id.string is zero-terminated unless the name fills all 8 bytes.
    g_piece->events.push_back({std::string(e->id.string, strnlen(e->id.string, sizeof e->id.string)), e->sample});
  }
  if (wav && count > 0) g_piece->audio.insert(g_piece->audio.end(), wav, wav + count);
  return 0;
}

std::string text_to_phonemes(const std::string& text) {
  std::string out;
  const void* cursor = text.c_str();
  // One clause per call; the cursor becomes null at the end. The bound only guards a cursor that
  // stopped moving (the parent's timeout would end that too).
  for (size_t calls = 0; cursor && calls <= text.size() + 1; ++calls) {
    const char* clause = espeak_TextToPhonemes(&cursor, espeakCHARS_UTF8, ' ' << 8);
    if (!clause) break;
    if (!out.empty()) out += "  ";
    out += clause;
  }
  return out;
}

void put_u32(std::string& out, uint32_t v) { out.append(reinterpret_cast<const char*>(&v), sizeof v); }
void put_i64(std::string& out, int64_t v) { out.append(reinterpret_cast<const char*>(&v), sizeof v); }
void put_bytes(std::string& out, std::string_view s) {
  put_u32(out, static_cast<uint32_t>(s.size()));
  out.append(s);
}

class Reader {
 public:
  Reader(std::string_view bytes, std::string_view kind) : bytes_(bytes), kind_(kind) {}
  template <typename T>
  T get() {
    T v{};
    std::memcpy(&v, take(sizeof v).data(), sizeof v);
    return v;
  }
  std::string_view take(size_t n) {
    if (n > bytes_.size()) malformed("truncated");
    const std::string_view head = bytes_.substr(0, n);
    bytes_.remove_prefix(n);
    return head;
  }
  std::string_view bytes() { return take(get<uint32_t>()); }
  // A count of items of at least `item_size` bytes each, checked against what is left.
  size_t count(size_t item_size) {
    const uint32_t n = get<uint32_t>();
    if (n > bytes_.size() / item_size) malformed("count");
    return n;
  }
  bool done() const { return bytes_.empty(); }
  [[noreturn]] void malformed(std::string_view why) const {
    throw Error("eSpeak NG child process: malformed " + std::string(kind_) + " (" + std::string(why) + ")");
  }

 private:
  std::string_view bytes_;
  std::string_view kind_;  // "answer" or "request"
};

constexpr std::string_view kMagicOk = "LKES1 ok";
constexpr std::string_view kMagicError = "LKES1 error";
constexpr std::string_view kMagicRequest = "LKES1 speak";

}  // namespace

void start_espeak(const std::string& voice, int words_per_minute) {
  const int rate = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr,
                                     espeakINITIALIZE_PHONEME_EVENTS | espeakINITIALIZE_DONT_EXIT);
  if (rate != kEspeakSampleRate)
    throw Error("eSpeak NG did not start (espeak_Initialize returned " + std::to_string(rate) +
                "; is espeak-ng-data installed? apt-get install espeak-ng)");
  if (espeak_SetVoiceByName(voice.c_str()) != EE_OK)
    throw Error("eSpeak NG has no voice '" + voice + "' (espeak-ng --voices lists them)");
  if (espeak_SetParameter(espeakRATE, words_per_minute, 0) != EE_OK)
    throw Error("eSpeak NG refused the rate " + std::to_string(words_per_minute) + " words per minute");
  espeak_SetSynthCallback(on_synth);
}

std::vector<EspeakPiece> speak_pieces(const std::vector<std::string>& texts) {
  std::vector<EspeakPiece> pieces(texts.size());
  for (size_t i = 0; i < pieces.size(); ++i) {
    const std::string& text = texts[i];
    g_piece = &pieces[i];
    const espeak_ERROR status = espeak_Synth(text.c_str(), text.size() + 1, 0, POS_CHARACTER, 0,
                                             espeakCHARS_UTF8, nullptr, nullptr);
    g_piece = nullptr;
    if (status != EE_OK)
      throw Error("eSpeak NG: espeak_Synth failed (" + std::to_string(static_cast<int>(status)) + ")");
    pieces[i].phonemes = text_to_phonemes(text);
  }
  return pieces;
}

std::string encode_espeak_request(const std::vector<std::string>& pieces) {
  std::string out(kMagicRequest);
  put_u32(out, static_cast<uint32_t>(pieces.size()));
  for (const std::string& p : pieces) put_bytes(out, p);
  return out;
}

std::vector<std::string> decode_espeak_request(std::string_view bytes) {
  if (!bytes.starts_with(kMagicRequest)) throw Error("eSpeak NG child process: malformed request (no header)");
  Reader r(bytes.substr(kMagicRequest.size()), "request");
  std::vector<std::string> pieces(r.count(sizeof(uint32_t)));
  for (std::string& p : pieces) p = r.bytes();
  if (!r.done()) r.malformed("trailing bytes");
  return pieces;
}

std::string encode_espeak_answer(const std::vector<EspeakPiece>& pieces) {
  std::string out(kMagicOk);
  put_u32(out, static_cast<uint32_t>(pieces.size()));
  for (const EspeakPiece& p : pieces) {
    put_bytes(out, std::string_view(reinterpret_cast<const char*>(p.audio.data()), p.audio.size() * sizeof(int16_t)));
    put_u32(out, static_cast<uint32_t>(p.events.size()));
    for (const EspeakEvent& e : p.events) {
      put_bytes(out, e.name);
      put_i64(out, e.sample);
    }
    put_bytes(out, p.phonemes);
  }
  return out;
}

std::string encode_espeak_error(std::string_view message) {
  std::string out(kMagicError);
  put_bytes(out, message);
  return out;
}

std::vector<EspeakPiece> decode_espeak_answer(std::string_view bytes) {
  if (bytes.starts_with(kMagicError)) {
    Reader r(bytes.substr(kMagicError.size()), "answer");
    throw Error(std::string(r.bytes()));
  }
  if (!bytes.starts_with(kMagicOk)) throw Error("eSpeak NG child process: malformed answer (no header)");
  Reader r(bytes.substr(kMagicOk.size()), "answer");
  std::vector<EspeakPiece> pieces(r.count(3 * sizeof(uint32_t)));
  for (EspeakPiece& p : pieces) {
    const std::string_view audio = r.bytes();
    if (audio.size() % sizeof(int16_t) != 0) r.malformed("audio");
    p.audio.resize(audio.size() / sizeof(int16_t));
    std::memcpy(p.audio.data(), audio.data(), audio.size());
    p.events.resize(r.count(sizeof(uint32_t) + sizeof(int64_t)));
    for (EspeakEvent& e : p.events) {
      e.name = r.bytes();
      e.sample = r.get<int64_t>();
    }
    p.phonemes = r.bytes();
  }
  if (!r.done()) r.malformed("trailing bytes");
  return pieces;
}

}  // namespace likeness::speech
