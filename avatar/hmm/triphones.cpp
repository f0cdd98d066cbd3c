#include "avatar/hmm/triphones.h"

#include "avatar/common/error.h"
#include "avatar/hmm/phones.h"

namespace likeness::hmm {

std::string triphone_name(std::string_view left, std::string_view centre, std::string_view right) {
  std::string name;
  if (!left.empty()) name.append(left).push_back('-');
  name.append(centre);
  if (!right.empty()) name.append("+").append(right);
  return name;
}

TriphoneName parse_triphone(std::string_view name) {
  TriphoneName out;
  if (const size_t minus = name.find('-'); minus != std::string_view::npos) {
    out.left = std::string(name.substr(0, minus));
    name.remove_prefix(minus + 1);
  }
  if (const size_t plus = name.find('+'); plus != std::string_view::npos) {
    out.right = std::string(name.substr(plus + 1));
    name = name.substr(0, plus);
  }
  out.centre = std::string(name);
  return out;
}

std::string_view context_phone(const TriphoneName& name, Context side) {
  const std::string& phone = side == Context::Left ? name.left : name.right;
  return phone.empty() ? kSilence : std::string_view(phone);
}

bool answers_yes(const Question& question, std::string_view phone) {
  for (const std::string& p : question.phones)
    if (p == phone) return true;
  return false;
}

// Empty: SIL gets contexts too. The lips before and after speech depend on the phone that follows
// or precedes the silence (they open ahead of a vowel, close ahead of an M); with SIL context-free
// the 89 held-out GRID clips' aperture r was 0.83, with SIL in context 0.88 (docs/training.md).
std::set<std::string, std::less<>> default_context_free() { return {}; }

std::vector<std::string> triphone_transcription(std::span<const std::string> phones,
                                                const std::set<std::string, std::less<>>& context_free) {
  std::vector<std::string> out;
  out.reserve(phones.size());
  for (size_t k = 0; k < phones.size(); ++k) {
    if (context_free.count(phones[k]) != 0) {
      out.push_back(phones[k]);
      continue;
    }
    const std::string_view left = k > 0 ? std::string_view(phones[k - 1]) : kSilence;
    const std::string_view right = k + 1 < phones.size() ? std::string_view(phones[k + 1]) : kSilence;
    out.push_back(triphone_name(left, phones[k], right));
  }
  return out;
}

int clone_triphones(ModelSet& set, std::span<const std::vector<std::string>> transcriptions) {
  std::set<std::string, std::less<>> wanted;
  for (const auto& transcription : transcriptions)
    for (const std::string& name : transcription)
      if (name.find_first_of("-+") != std::string::npos && set.hmms.find(name) == set.hmms.end()) wanted.insert(name);
  int added = 0;
  for (const std::string& name : wanted) {
    const TriphoneName parts = parse_triphone(name);
    const auto centre = set.hmms.find(parts.centre);
    if (centre == set.hmms.end())
      throw Error("triphone '" + name + "': no monophone '" + parts.centre + "' to clone");
    Hmm model;
    model.transition = centre->second.transition;
    for (const int s : centre->second.states) {
      State copy = set.states[s];
      model.states.push_back(static_cast<int>(set.states.size()));
      set.states.push_back(std::move(copy));
    }
    set.hmms.emplace(name, std::move(model));
    ++added;
  }
  return added;
}

}  // namespace likeness::hmm
