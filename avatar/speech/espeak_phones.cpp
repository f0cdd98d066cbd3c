#include "avatar/speech/espeak_phones.h"

namespace likeness::speech {
namespace {

using Kind = EspeakPhoneKind;

struct Entry {
  std::string_view name;
  Kind kind;
  std::string_view first;
  std::string_view second;
  bool vowel;    // carries lexical stress
  bool closure;  // a stop reported at its release
  bool syllabic = false;
};

constexpr Entry sound(std::string_view name, std::string_view first, std::string_view second = {}) {
  return {name, Kind::kSound, first, second, false, false};
}
constexpr Entry vowel(std::string_view name, std::string_view first, std::string_view second = {}) {
  return {name, Kind::kSound, first, second, true, false};
}
constexpr Entry stop(std::string_view name, std::string_view first) {
  return {name, Kind::kSound, first, {}, false, true};
}
constexpr Entry syllabic(std::string_view name, std::string_view consonant) {
  return {name, Kind::kSound, "AH", consonant, true, false, true};
}
constexpr Entry pause(std::string_view name) { return {name, Kind::kPause, {}, {}, false, false}; }
constexpr Entry marker(std::string_view name) { return {name, Kind::kMarker, {}, {}, false, false}; }

// Comments name the sound (IPA) and an English word where the en-us voice uses it.
constexpr Entry kTable[] = {
    // Pauses ("_:" ends a clause, "_" a sentence, "_!" "_|" short breaks inside words).
    pause("_"), pause("_:"), pause("_::"), pause("_!"), pause("_|"), pause("||"), pause("_^_"),
    pause("_X1"), pause("_;_"), pause("1"), pause(""),
    // Stress marks and virtual phonemes: never sounded.
    marker("'"), marker("''"), marker("'!"), marker(","), marker(",,"), marker("%"), marker("%%"),
    marker("="), marker(":"), marker("-"), marker("#@"), marker("#a"), marker("#e"), marker("#i"),
    marker("#o"), marker("#u"),

    // Schwas and the strut vowel: AH (stress separates AH0 "about" from AH1 "but").
    vowel("@", "AH"),   // ə  hello
    vowel("@-", "AH"),  // ə before a syllabic consonant: additional
    vowel("@2", "AH"),  // ə  the
    vowel("@5", "AH"),  // ə  to
    vowel("@#", "AH"),
    vowel("a#", "AH"),  // ə  about
    vowel("a#2", "AH"),
    vowel("a2", "AH"),  // unstressed a
    vowel("V", "AH"),   // ʌ  but
    // Front vowels.
    vowel("a", "AE"),   // æ  aback
    vowel("aa", "AE"),  // æ  (bath) advantage, photograph
    vowel("a/", "AE"),
    vowel("E", "EH"),   // ɛ  bed
    vowel("E#", "EH"), vowel("E2", "EH"), vowel("e#", "EH"),
    vowel("e", "EY"), vowel("e:", "EY"),
    vowel("eI", "EY"),  // eɪ day
    vowel("I", "IH"),   // ɪ  kit
    vowel("I#", "IH"),  // ɨ  abated
    vowel("I2", "IH"),  // ɪ  unstressed: abandon
    vowel("I2#", "IH"),
    vowel("i", "IY"),   // i  happy
    vowel("i:", "IY"),  // iː fleece
    // Back vowels.
    vowel("A:", "AA"),  // ɑː father
    vowel("A#", "AA"),
    vowel("A~", "AA"),  // ɑ̃  croissant
    vowel("0", "AA"),   // ɑ  lot (en-us)
    vowel("0#", "AA"), vowel("02", "AA"),
    vowel("O", "AO"),   // ɔ  alternator
    vowel("O:", "AO"),  // ɔː thought
    vowel("O2", "AO"),  // ɔ  accost
    vowel("O~", "AO"),  // ɔ̃  denouement
    vowel("o", "OW"), vowel("o:", "OW"),
    vowel("oU", "OW"),  // oʊ go
    vowel("oU#", "OW"),
    vowel("U", "UH"),   // ʊ  foot
    vowel("u", "UW"),
    vowel("u:", "UW"),  // uː goose
    // Diphthongs.
    vowel("aI", "AY"), vowel("aI2", "AY"),
    vowel("aU", "AW"),
    vowel("OI", "OY"),
    // R-coloured vowels.
    vowel("3", "ER"),   // ɚ  butter
    vowel("3:", "ER"),  // ɜː bird
    vowel("IR", "ER"), vowel("VR", "ER"),  // Scottish bird, word
    vowel("A@", "AA", "R"),   // ɑɹ car
    vowel("e@", "EH", "R"),   // ɛɹ bear
    vowel("i@3", "IH", "R"),  // ɪɹ beer
    vowel("O@", "AO", "R"),   // ɔɹ abort
    vowel("o@", "AO", "R"),   // oɹ abhor
    vowel("U@", "UH", "R"),   // ʊɹ allure
    // A vowel and a schwa in one phoneme.
    vowel("aI3", "AY", "ER"),  // fire
    vowel("aU@", "AW", "ER"),  // hour (en)
    vowel("aI@", "AY", "AH"),  // aisle, alliance
    vowel("i@", "IY", "AH"),   // academia
    // Syllabic consonants.
    syllabic("@L", "L"),   // bottle
    syllabic("l-", "L"),
    syllabic("n-", "N"),   // button
    syllabic("m-", "M"),
    syllabic("N-", "NG"),
    sound("r-", "ER"),        // syllabic r: acreage, administering

    // Stops: the event marks the release; the closure comes before it (espeak_timing).
    stop("p", "P"), stop("b", "B"),
    stop("t", "T"), stop("t2", "T"), stop("t[", "T"),
    stop("d", "D"), stop("d[", "D"), stop("d#", "D"),
    stop("k", "K"), stop("g", "G"),
    stop("c", "K"), stop("J", "G"), stop("q", "K"),  // palatal and uvular stops
    stop("?", "T"),  // glottal stop: the CMU dictionary writes T (button)
    stop("tS", "CH"), stop("tS;", "CH"), stop("dZ", "JH"), stop("dZ;", "JH"),
    // Flaps: a tap, no closure worth moving.
    sound("t#", "T"),  // ɾ  butter, water
    sound("*", "D"),
    // Fricatives.
    sound("f", "F"), sound("v", "V"), sound("v#", "V"),
    sound("B", "B"),  // β: bilabial, so the lips meet as for B
    sound("T", "TH"), sound("D", "DH"),
    sound("s", "S"), sound("s.", "S"), sound("s;", "S"),
    sound("z", "Z"), sound("z.", "Z"), sound("z;", "Z"), sound("z#", "Z"), sound("z/2", "Z"),
    sound("S", "SH"), sound("S;", "SH"), sound("Z", "ZH"), sound("Z;", "ZH"),
    sound("h", "HH"), sound("C", "HH"), sound("X", "HH"), sound("#X1", "HH"),
    sound("x", "K"),  // x  loch, Bach: the CMU dictionary writes K
    sound("Q", "G"), sound("Q^", "G"), sound("Q\"", "G"),  // ɣ
    sound("J^", "Y"),
    sound("l#", "L"),  // ɬ  Llanelli
    sound("w#", "W"),
    // Nasals.
    sound("m", "M"), sound("n", "N"), sound("n.", "N"), sound("n^", "N"), sound("N", "NG"),
    // Liquids and glides.
    sound("r", "R"), sound("r/", "R"), sound("R", "R"), sound("R2", "R"), sound("R3", "R"),
    sound("r\"", "R"), sound("r.", "R"), sound("**", "R"),
    sound("l", "L"), sound("l/", "L"), sound("l/2", "L"), sound("l/3", "L"), sound("l^", "L"),
    sound("l.", "L"), sound("L", "L"), sound("L/", "L"),
    sound("j", "Y"),
    sound(";", "Y"),  // the i-glide between two vowels: abbreviate
    sound("w", "W"),
};

const Entry* find(std::string_view name) {
  for (const Entry& e : kTable)
    if (e.name == name) return &e;
  return nullptr;
}

}  // namespace

EspeakPhone map_espeak_phone(std::string_view name) {
  const Entry* e = find(name);
  if (!e && name.starts_with('_')) return {Kind::kPause, {}, false};  // every pause is "_..."
  if (!e) return {Kind::kSound, {kUnknownEspeakPhoneFallback, {}}, false};
  return {e->kind, {e->first, e->second}, true, e->closure, e->syllabic};
}

bool is_espeak_vowel(std::string_view name) {
  const Entry* e = find(name);
  return e && e->vowel;
}

std::vector<std::string_view> known_espeak_phones() {
  std::vector<std::string_view> names;
  for (const Entry& e : kTable) names.push_back(e.name);
  return names;
}

}  // namespace likeness::speech
