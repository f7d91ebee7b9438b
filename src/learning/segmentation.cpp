#include "learning/segmentation.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace cogil {

using namespace segmentation;

namespace {

// [first, last] of the samples within +-half seconds of sample i.
std::pair<std::size_t, std::size_t> around(const std::vector<Sample>& s, std::size_t i,
                                           double half) {
  std::size_t a = i, b = i;
  while (a > 0 && s[i].t - s[a - 1].t <= half) --a;
  while (b + 1 < s.size() && s[b + 1].t - s[i].t <= half) ++b;
  return {a, b};
}

struct Run {
  std::size_t first, last;
};

std::vector<Run> rests(const Demonstration& demo, const std::vector<double>& speed) {
  const double peak = *std::max_element(speed.begin(), speed.end());
  const double slow = std::max(kRestSpeed, kRestFraction * peak);
  const auto& s = demo.samples;
  std::vector<Run> runs;
  for (std::size_t i = 0; i < s.size();) {
    if (speed[i] >= slow) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < s.size() && speed[j + 1] < slow) ++j;
    // A blip of jitter above the threshold does not end a rest.
    if (!runs.empty() && s[i].t - s[runs.back().last].t <= kRestGap)
      runs.back().last = j;
    else
      runs.push_back({i, j});
    i = j + 1;
  }
  std::erase_if(runs, [&](const Run& r) { return s[r.last].t - s[r.first].t < kMinRest; });
  return runs;
}

}  // namespace

std::vector<double> hand_speed(const Demonstration& demo) {
  const auto& s = demo.samples;
  std::vector<Vec3> smooth(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto [a, b] = around(s, i, kSmoothing);
    Vec3 sum = Vec3::Zero();
    for (std::size_t k = a; k <= b; ++k) sum += s[k].hand;
    smooth[i] = sum / static_cast<double>(b - a + 1);
  }
  std::vector<double> speed(s.size(), 0.0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto [a, b] = around(s, i, kSmoothing);
    if (b > a) speed[i] = (smooth[b] - smooth[a]).norm() / (s[b].t - s[a].t);
  }
  return speed;
}

std::vector<std::size_t> segment_boundaries(const Demonstration& sequence) {
  const auto& s = sequence.samples;
  const std::size_t last = s.size() - 1;
  const std::vector<double> speed = hand_speed(sequence);
  const std::vector<Run> runs = rests(sequence, speed);
  struct Candidate {
    std::size_t index;
    bool gripper;
  };
  std::vector<Candidate> candidates;
  std::vector<bool> rest_has_event(runs.size(), false);
  for (std::size_t i = 1; i <= last; ++i) {
    if (s[i].grip == s[i - 1].grip) continue;
    const auto run = std::find_if(runs.begin(), runs.end(),
                                  [&](const Run& r) { return r.first <= i && i <= r.last; });
    if (run != runs.end()) {
      rest_has_event[static_cast<std::size_t>(run - runs.begin())] = true;
      candidates.push_back({run->first, true});
      candidates.push_back({run->last, true});
    } else {
      const auto [a, b] = around(s, i, kGripHalf);
      candidates.push_back({a, true});
      candidates.push_back({b, true});
    }
  }
  for (std::size_t r = 0; r < runs.size(); ++r) {
    // Rests at either end (within two smoothing widths, where the speed estimate is one-sided
    // and noisier) are no boundary.
    if (rest_has_event[r] || s[runs[r].first].t - s.front().t <= 2 * kSmoothing ||
        s.back().t - s[runs[r].last].t <= 2 * kSmoothing)
      continue;
    const auto low = std::min_element(speed.begin() + static_cast<long>(runs[r].first),
                                      speed.begin() + static_cast<long>(runs[r].last) + 1);
    candidates.push_back({static_cast<std::size_t>(low - speed.begin()), false});
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& a, const Candidate& b) { return a.index < b.index; });

  // Keep boundaries at least kMinSegment apart; a gripper boundary displaces a rest boundary.
  std::vector<Candidate> kept = {{0, true}};
  for (const Candidate& c : candidates) {
    if (c.index == 0 || c.index >= last) continue;
    if (s[c.index].t - s[kept.back().index].t >= kMinSegment) {
      kept.push_back(c);
    } else if (c.gripper && !kept.back().gripper && kept.size() > 1) {
      kept.back() = c;
    }
  }
  while (kept.size() > 1 && s[last].t - s[kept.back().index].t < kMinSegment) kept.pop_back();
  std::vector<std::size_t> out;
  for (const Candidate& c : kept) out.push_back(c.index);
  out.push_back(last);
  return out;
}

Demonstration extract(const Demonstration& sequence, std::size_t begin, std::size_t end) {
  const auto& s = sequence.samples;
  if (begin >= end || end >= s.size())
    throw_input_error("segment", "[" + std::to_string(begin) + ", " + std::to_string(end) + "]", "",
                      "is not a range of at least two samples of the sequence");
  Vec3 object = sequence.target.start;
  Vec3 offset = Vec3::Zero();
  Vec3 at_begin = object;
  for (std::size_t i = 0; i <= end; ++i) {
    if (s[i].grip == 1 && (i == 0 || s[i - 1].grip == 0)) offset = object - s[i].hand;
    if (s[i].grip == 1) object = s[i].hand + offset;
    if (i == begin) at_begin = object;
  }
  Demonstration part = sequence;
  part.samples.assign(s.begin() + static_cast<long>(begin), s.begin() + static_cast<long>(end) + 1);
  part.target.start = at_begin;
  part.target.end = end == s.size() - 1 ? sequence.target.end : object;
  return part;
}

std::vector<Segment> segment(const Demonstration& sequence) {
  const std::vector<std::size_t> b = segment_boundaries(sequence);
  std::vector<Segment> segments;
  for (std::size_t k = 0; k + 1 < b.size(); ++k)
    segments.push_back({b[k], b[k + 1], extract(sequence, b[k], b[k + 1])});
  return segments;
}

Expected<std::vector<SegmentGroup>> recognize(const std::vector<Demonstration>& sequences,
                                              const std::vector<KnownBehavior>& known) {
  if (sequences.empty())
    return Unexpected{input_error_text("sequences", "", "", "is empty: nothing to segment")};
  std::vector<std::vector<Segment>> split;
  for (const Demonstration& d : sequences) split.push_back(segment(d));
  for (std::size_t i = 1; i < split.size(); ++i)
    if (split[i].size() != split[0].size())
      return Unexpected{input_error_text(
          "sequences", "[" + std::to_string(i) + "]", std::to_string(split[i].size()) + " segments",
          "differ from the first demonstration's " + std::to_string(split[0].size()) +
              ": demonstrate the same sequence")};
  std::vector<SegmentGroup> groups(split[0].size());
  for (std::size_t k = 0; k < groups.size(); ++k) {
    SegmentGroup& g = groups[k];
    std::vector<Demonstration> demos;
    for (const auto& segments : split) {
      g.instances.push_back(segments[k]);
      demos.push_back(segments[k].demonstration);
    }
    g.scores = score(demos);
    g.features = generalize(g.scores);
    for (const KnownBehavior& b : known)
      if (b.features.pre == g.features.pre && b.features.post == g.features.post &&
          (demos.size() < 2 || b.features.internal == g.features.internal))
        g.matches.push_back(b.name);
  }
  return groups;
}

}  // namespace cogil
