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

std::string quinphone_name(std::string_view left_left, std::string_view left, std::string_view centre,
                           std::string_view right, std::string_view right_right) {
  std::string name;
  if (!left_left.empty()) name.append(left_left).push_back('^');
  name += triphone_name(left, centre, right);
  if (!right_right.empty()) name.append("=").append(right_right);
  return name;
}

TriphoneName parse_triphone(std::string_view name) {
  TriphoneName out;
  if (const size_t caret = name.find('^'); caret != std::string_view::npos) {
    out.left_left = std::string(name.substr(0, caret));
    name.remove_prefix(caret + 1);
  }
  if (const size_t equals = name.find('='); equals != std::string_view::npos) {
    out.right_right = std::string(name.substr(equals + 1));
    name = name.substr(0, equals);
  }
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
  const std::string* phone = &name.left;
  switch (side) {
    case Context::Left: phone = &name.left; break;
    case Context::Right: phone = &name.right; break;
    case Context::LeftLeft: phone = &name.left_left; break;
    case Context::RightRight: phone = &name.right_right; break;
  }
  return phone->empty() ? kSilence : std::string_view(*phone);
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
                                                const std::set<std::string, std::less<>>& context_free, int width) {
  if (width != 1 && width != 2) throw Error("context width " + std::to_string(width) + " is not 1 or 2");
  const auto at = [&](size_t k, int offset) -> std::string_view {
    const long long i = static_cast<long long>(k) + offset;
    return i >= 0 && i < static_cast<long long>(phones.size()) ? std::string_view(phones[static_cast<size_t>(i)])
                                                               : std::string_view(kSilence);
  };
  std::vector<std::string> out;
  out.reserve(phones.size());
  for (size_t k = 0; k < phones.size(); ++k) {
    if (context_free.count(phones[k]) != 0) {
      out.push_back(phones[k]);
      continue;
    }
    if (width == 2)
      out.push_back(quinphone_name(at(k, -2), at(k, -1), phones[k], at(k, 1), at(k, 2)));
    else
      out.push_back(triphone_name(at(k, -1), phones[k], at(k, 1)));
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
