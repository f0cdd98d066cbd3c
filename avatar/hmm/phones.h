#pragma once
// The CMU phone set of the paper (section 3.1): 39 phones plus SIL. Twelve vowels are modelled in
// a stressed (1) and an unstressed (0) variant (AA0/AA1, ...); the other three vowels (AW, OY,
// UH) and the consonants carry no stress mark. Secondary stress (2) counts as stressed.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace likeness::hmm {

inline constexpr std::string_view kSilence = "SIL";

// The 39 base phones (no stress digits), vowels first.
std::span<const std::string_view> cmu_phones();

bool is_vowel(std::string_view base);
// The paper's twelve vowels with separate stressed and unstressed models.
bool has_stress_variants(std::string_view base);

// "AA1" -> "AA"; names without a trailing digit are returned as they are.
std::string base_phone(std::string_view phone);

// Every model name the paper's inventory uses: consonants, AW OY UH, X0 and X1 of the twelve,
// and SIL (52 names).
std::vector<std::string> model_phones();

// One step of the phonetic-class backoff for a centre phone that has no trained model (GRID never
// says ER HH NG OY SH UH ZH, nor some unstressed vowels). The chain from any phone ends at SIL
// within a few steps; the full table is in phones.cpp and the module's report. Returns nullopt
// for SIL. Accepts AA, AA1, AA2 (-> stressed) and AW1 (-> AW); throws likeness::Error for a name
// that is not a CMU phone.
std::optional<std::string> backoff_centre(std::string_view phone);

// `phone`, then backoff_centre() of it, and so on down to SIL.
std::vector<std::string> backoff_chain(std::string_view phone);

}  // namespace likeness::hmm
