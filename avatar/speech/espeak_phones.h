#pragma once
// eSpeak NG's English phoneme names (the mnemonics its PHONEME events and espeak_TextToPhonemes
// carry: "s E aI D 3: @ oU i:") mapped to the CMU phone set (phone_set.h).
//
// The table covers every name in the phoneme tables the English voices use (en, en-us, en-rp,
// en-sc, en-n, en-wi, en-wm, en-us-nyc in eSpeak NG 1.51's phontab, which include base and base1)
// and so every name the en-us voice emits. Names that fold a vowel and a following sound into one
// eSpeak phoneme become two CMU phones, the way the CMU dictionary spells those words:
//   r-coloured vowels  A@ -> AA R ("car"), e@ -> EH R, i@3 -> IH R, O@ o@ -> AO R, U@ -> UH R
//   vowel + schwa      aI3 -> AY ER ("fire"), aU@ -> AW ER, aI@ -> AY AH, i@ -> IY AH ("-ia")
//   syllabic sounds    @L l- -> AH L ("bottle"), n- -> AH N ("button"), m- -> AH M, N- -> AH NG
// The schwas (@ @- @2 a# ...) and V are AH: the CMU set has no AX, stress tells them apart.
// 3 and 3: are ER; r- (eSpeak's syllabic r, which follows 3 in "our", "acreage") is ER too, and
// espeak_timing merges it into a preceding ER so "our" is AW ER, not AW ER ER.
#include <array>
#include <string_view>
#include <vector>

namespace likeness::speech {

enum class EspeakPhoneKind {
  kSound,   // one or two CMU phones
  kPause,   // a pause: SIL
  kMarker,  // a stress or boundary marker with no sound of its own: no phone (its time, if any,
            // stays with the phone before it)
};

struct EspeakPhone {
  EspeakPhoneKind kind = EspeakPhoneKind::kSound;
  std::array<std::string_view, 2> cmu{};  // kSound: the CMU phones, the second may be empty
  bool known = true;                       // false: not in the table, the fallback was used
  bool closure_before_release = false;     // a stop whose event marks its release (espeak_timing)
  bool syllabic = false;                   // a syllabic consonant: AH + the consonant

  int size() const { return cmu[1].empty() ? 1 : 2; }
};

// The CMU phone an unknown name becomes: a neutral half-open mouth, never a closed one while
// sound plays. Unknown names are counted in the synthesiser's warnings.
inline constexpr std::string_view kUnknownEspeakPhoneFallback = "AH";

// Never throws: an unknown name gives {kSound, {"AH"}, known = false}, or {kPause, known = false}
// when it starts with '_' as all of eSpeak's pauses do.
EspeakPhone map_espeak_phone(std::string_view name);

// True for the names that carry lexical stress (eSpeak's vowels, syllabic consonants included).
bool is_espeak_vowel(std::string_view name);

// Every name in the table, in table order.
std::vector<std::string_view> known_espeak_phones();

}  // namespace likeness::speech
