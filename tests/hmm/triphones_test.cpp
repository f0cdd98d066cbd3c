// Triphone names, cross-word transcriptions with SIL context-free, cloning with tied transitions.
#include <gtest/gtest.h>

#include "avatar/common/error.h"
#include "avatar/hmm/triphones.h"

namespace likeness::hmm {
namespace {

TEST(Triphones, NamesRoundTrip) {
  EXPECT_EQ(triphone_name("B", "IH1", "N"), "B-IH1+N");
  EXPECT_EQ(triphone_name("", "IH1", "N"), "IH1+N");
  EXPECT_EQ(triphone_name("B", "IH1", ""), "B-IH1");
  const TriphoneName t = parse_triphone("SIL-B+IH1");
  EXPECT_EQ(t.left, "SIL");
  EXPECT_EQ(t.centre, "B");
  EXPECT_EQ(t.right, "IH1");
  EXPECT_EQ(parse_triphone("AA1").centre, "AA1");
  EXPECT_EQ(context_phone(parse_triphone("AA1+T"), Context::Left), "SIL");
}

TEST(Triphones, CrossWordContextsWithSilInContext) {
  // "bin blue" with a pause after bin: B IH1 N | SIL | B L UW1. SIL gets its neighbours too (the
  // lips before speech move toward the first phone); the utterance's ends count as silence.
  const std::vector<std::string> phones = {"SIL", "B", "IH1", "N", "SIL", "B", "L", "UW1", "SIL"};
  EXPECT_EQ(triphone_transcription(phones),
            (std::vector<std::string>{"SIL-SIL+B", "SIL-B+IH1", "B-IH1+N", "IH1-N+SIL", "N-SIL+B", "SIL-B+L",
                                      "B-L+UW1", "L-UW1+SIL", "UW1-SIL+SIL"}));
  // A context-free set given explicitly keeps those phones bare.
  EXPECT_EQ(triphone_transcription(phones, {"SIL"}),
            (std::vector<std::string>{"SIL", "SIL-B+IH1", "B-IH1+N", "IH1-N+SIL", "SIL", "SIL-B+L", "B-L+UW1",
                                      "L-UW1+SIL", "SIL"}));
  // No pause: the context crosses the word boundary.
  const std::vector<std::string> joined = {"N", "B", "L"};
  EXPECT_EQ(triphone_transcription(joined), (std::vector<std::string>{"SIL-N+B", "N-B+L", "B-L+SIL"}));
}

TEST(Triphones, QuinphoneNamesRoundTrip) {
  EXPECT_EQ(quinphone_name("S", "B", "IH1", "N", "SIL"), "S^B-IH1+N=SIL");
  EXPECT_EQ(quinphone_name("", "B", "IH1", "N", ""), "B-IH1+N") << "without the far phones: a triphone";
  const TriphoneName q = parse_triphone("S^B-IH1+N=SIL");
  EXPECT_EQ(q.left_left, "S");
  EXPECT_EQ(q.left, "B");
  EXPECT_EQ(q.centre, "IH1");
  EXPECT_EQ(q.right, "N");
  EXPECT_EQ(q.right_right, "SIL");
  EXPECT_EQ(context_phone(q, Context::LeftLeft), "S");
  EXPECT_EQ(context_phone(q, Context::RightRight), "SIL");
  // A triphone asked about the phones two away reads them as SIL, as missing neighbours are.
  EXPECT_EQ(context_phone(parse_triphone("B-IH1+N"), Context::LeftLeft), "SIL");
  EXPECT_EQ(parse_triphone("B-IH1+N").left_left, "");
}

TEST(Triphones, WidthTwoTranscriptionSeesTwoPhonesEachSide) {
  const std::vector<std::string> phones = {"SIL", "B", "IH1", "N", "SIL"};
  EXPECT_EQ(triphone_transcription(phones, default_context_free(), 2),
            (std::vector<std::string>{"SIL^SIL-SIL+B=IH1", "SIL^SIL-B+IH1=N", "SIL^B-IH1+N=SIL", "B^IH1-N+SIL=SIL",
                                      "IH1^N-SIL+SIL=SIL"}));
  EXPECT_EQ(triphone_transcription(phones, default_context_free(), 1), triphone_transcription(phones));
  EXPECT_THROW(triphone_transcription(phones, default_context_free(), 3), Error);
}

TEST(Triphones, ClonesCopyStatesAndTieTransitions) {
  ModelSet set;
  set.dim = 2;
  set.variance_floor = Eigen::VectorXd::Constant(2, 1e-3);
  add_model(set, "B", left_to_right_transitions(2));
  add_model(set, "SIL", left_to_right_transitions(3));
  set.states[0].mean << 1.0, 2.0;
  const std::vector<std::vector<std::string>> transcriptions = {
      triphone_transcription(std::vector<std::string>{"SIL", "B", "B", "SIL"})};
  EXPECT_EQ(clone_triphones(set, transcriptions), 4);  // SIL-SIL+B, SIL-B+B, B-B+SIL, B-SIL+SIL
  EXPECT_EQ(clone_triphones(set, transcriptions), 0) << "already there";
  const Hmm& tri = set.hmm("SIL-B+B");
  EXPECT_EQ(tri.transition, set.hmm("B").transition);
  ASSERT_EQ(tri.states.size(), 2u);
  EXPECT_NE(tri.states[0], set.hmm("B").states[0]) << "own copy of each state";
  EXPECT_EQ(set.states[tri.states[0]].mean, set.states[0].mean);
  EXPECT_EQ(set.states.size(), 5u + 2u * 2u + 2u * 3u);  // monophones, 2 B and 2 SIL triphones
  EXPECT_NO_THROW(validate(set, "test"));
  const std::vector<std::vector<std::string>> unknown = {{"SIL-Q+B"}};
  EXPECT_THROW(clone_triphones(set, unknown), Error);
}

}  // namespace
}  // namespace likeness::hmm
