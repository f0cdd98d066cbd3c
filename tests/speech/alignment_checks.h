#pragma once
// Test helpers for SpeechAligner results: the phone-timing contract, and boundary comparisons.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "avatar/speech/phone_set.h"
#include "avatar/speech/speech_aligner.h"

namespace likeness::speech::test {

// The contract of phone_timing.h: CMU phones or SIL, contiguous, ordered, covering the audio;
// stress only on vowels; words inside the audio, in order, and covering non-SIL phones.
inline void expect_contract(const SpeechAlignment& a, double duration) {
  const auto& ph = a.timing.phones;
  ASSERT_FALSE(ph.empty());
  EXPECT_NEAR(a.timing.duration, duration, 1e-9);
  EXPECT_EQ(ph.front().start, 0.0);
  EXPECT_DOUBLE_EQ(ph.back().end, duration);
  for (size_t k = 0; k < ph.size(); ++k) {
    EXPECT_GT(ph[k].end, ph[k].start) << k << " " << ph[k].phone;
    if (k > 0) {
      EXPECT_EQ(ph[k].start, ph[k - 1].end) << k;
      EXPECT_FALSE(ph[k].phone == "SIL" && ph[k - 1].phone == "SIL") << "neighbouring SILs at " << k;
    }
    EXPECT_TRUE(ph[k].phone == "SIL" || is_cmu_phone(ph[k].phone)) << ph[k].phone;
    EXPECT_TRUE(ph[k].stress >= 0 && ph[k].stress <= 2);
    if (!is_vowel(ph[k].phone)) {
      EXPECT_EQ(ph[k].stress, 0) << ph[k].phone;
    }
  }
  for (size_t k = 0; k < a.words.size(); ++k) {
    EXPECT_GE(a.words[k].start, 0.0);
    EXPECT_GT(a.words[k].end, a.words[k].start) << a.words[k].word;
    EXPECT_LE(a.words[k].end, duration);
    if (k > 0) {
      EXPECT_GE(a.words[k].start, a.words[k - 1].end - 1e-9) << a.words[k].word;
    }
  }
}

inline double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * double(v.size() - 1) + 0.5)];
}

}  // namespace likeness::speech::test
