#pragma once
// Context-dependent models (paper, section 3.2): triphones named as HTK does, "L-C+R" for centre
// C between left neighbour L and right neighbour R.
//
// Contexts are taken across word boundaries (cross-word triphones) as well as within words:
// coarticulation on the face does not stop at a word boundary, and the transcriptions here are
// phone sequences that already run across words. SIL is context-free: it never becomes a
// triphone (the face at rest does not depend on its neighbours), but it is a context of its
// neighbours ("SIL-B+IH1": a B from rest). At the ends of an utterance the missing neighbour is
// taken as SIL, so every triphone has both contexts.
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "avatar/hmm/model_set.h"

namespace likeness::hmm {

struct TriphoneName {
  std::string left, centre, right;  // left/right empty when the name has no such context
  std::string left_left, right_right;  // the phones two away (quinphones), empty otherwise
};

std::string triphone_name(std::string_view left, std::string_view centre, std::string_view right);
// A quinphone, HTK's way: "LL^L-C+R=RR" (wider coarticulation: lip rounding is anticipated over
// a consonant or two, docs/training.md).
std::string quinphone_name(std::string_view left_left, std::string_view left, std::string_view centre,
                           std::string_view right, std::string_view right_right);

// "LL^L-C+R=RR", "L-C+R", "L-C", "C+R" or "C". Phone names contain none of '^', '-', '+', '='.
TriphoneName parse_triphone(std::string_view name);

// The neighbour a question asks about; SIL when the name has no such context.
std::string_view context_phone(const TriphoneName& name, Context side);

// Whether `phone` is one of the question's phones.
bool answers_yes(const Question& question, std::string_view phone);

// The default context-free set: empty (every phone, SIL included, gets its neighbours).
std::set<std::string, std::less<>> default_context_free();

// Monophone transcription -> triphone transcription (context-free phones kept as they are);
// `width` 2 gives quinphones (the phones two away too, SIL beyond the ends).
std::vector<std::string> triphone_transcription(std::span<const std::string> phones,
                                                const std::set<std::string, std::less<>>& context_free =
                                                    default_context_free(),
                                                int width = 1);

// Adds an HMM for every triphone in `transcriptions` that the set lacks, cloned from its centre
// monophone: fresh copies of the centre's states (so each triphone re-estimates its own
// Gaussians) and the centre's transition matrix by index, i.e. tied (HTK's TI of transitions; a
// phone's timing is learned from all its contexts, as the clustered set needs no more). Names
// without a context (SIL, monophones) are skipped. Returns how many were added; throws
// likeness::Error when a centre has no monophone.
int clone_triphones(ModelSet& set, std::span<const std::vector<std::string>> transcriptions);

}  // namespace likeness::hmm
