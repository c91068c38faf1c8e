#include "timeline/auto_behaviour.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace yuz {

namespace {

// SplitMix64: a small, well-mixed generator whose sequence depends only on the seed, so the
// behaviour is the same on every platform and thread count (std:: distributions are not).
class Random {
  public:
    explicit Random(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    double uniform(double lo, double hi) {  // [lo, hi)
        return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53;
    }

  private:
    std::uint64_t state_;
};

bool near_a_move(const LidTrack& track, Ticks from, Ticks to, Ticks clearance) {
    for (const LidMove& m : track.moves)
        if (m.start < to + clearance && m.end() + clearance > from) return true;
    return false;
}

void insert_blink(LidTrack& track, Ticks at, Ticks close, Ticks open) {
    track.moves.push_back({at, close, 0, 1});
    track.moves.push_back({at + close, open, 1, 0});
    std::sort(track.moves.begin(), track.moves.end(),
              [](const LidMove& a, const LidMove& b) { return a.start < b.start; });
}

}  // namespace

BlinkTracks add_auto_blinks(const BlinkTracks& scripted, const LetterTimes& times,
                            const AnimationDesc& settings) {
    BlinkTracks out = scripted;
    if (!settings.automatic.blinks) return out;
    Random random(settings.automatic.seed ^ 0x626C696E6B73ull);  // "blinks": its own stream
    const Ticks close = std::max<Ticks>(1, ticks_from_seconds(settings.blink_close_duration));
    const Ticks open = std::max<Ticks>(1, ticks_from_seconds(settings.blink_open_duration));
    const Ticks clearance = ticks_from_seconds(kAutoBlinkClearance);
    const Ticks min_gap = ticks_from_seconds(kAutoBlinkMinInterval);
    const Ticks end = times.end;

    // A blink fits at `at` if it is over by the end, clear of every scripted lid move, both lids
    // are open there, and it is not too soon after the last automatic one.
    Ticks last = -min_gap;
    auto try_blink = [&](Ticks at) {
        const Ticks over = at + close + open;
        if (at < 0 || over > end || at - last < min_gap) return false;
        for (const LidTrack* t : {&scripted.left, &scripted.right})
            if (near_a_move(*t, at, over, clearance) || t->at(at) != 0.0) return false;
        insert_blink(out.left, at, close, open);
        insert_blink(out.right, at, close, open);
        last = at;
        return true;
    };

    // Candidate times in order: the start of every pause, and a natural-rate clock that starts
    // over after each blink.
    std::vector<Ticks> pauses;
    const Ticks pause = ticks_from_seconds(kAutoBlinkPause);
    for (std::size_t k = 0; k + 1 < times.letters.size(); ++k)
        if (times.letters[k + 1].start - times.letters[k].end() >= pause)
            pauses.push_back(times.letters[k].end());
    if (!times.letters.empty() && end - times.letters.back().end() >= pause)
        pauses.push_back(times.letters.back().end());

    Ticks clock = ticks_from_seconds(
        random.uniform(kAutoBlinkMinInterval * 0.5, kAutoBlinkMaxInterval * 0.75));
    std::size_t p = 0;
    while (clock < end || p < pauses.size()) {
        if (p < pauses.size() && pauses[p] <= clock) {
            if (try_blink(pauses[p]))
                clock = pauses[p] + ticks_from_seconds(random.uniform(kAutoBlinkMinInterval,
                                                                      kAutoBlinkMaxInterval));
            ++p;
            continue;
        }
        if (clock >= end) break;
        try_blink(clock);  // if it does not fit (a scripted blink is near), wait for the next
        clock += ticks_from_seconds(random.uniform(kAutoBlinkMinInterval, kAutoBlinkMaxInterval));
    }
    return out;
}

std::vector<GazeShift> auto_gaze_shifts(const LetterTimes& times, const AnimationDesc& settings) {
    std::vector<GazeShift> shifts;
    if (!settings.automatic.gaze) return shifts;
    Random random(settings.automatic.seed ^ 0x67617A65ull);  // "gaze"
    const Ticks saccade = ticks_from_seconds(kSaccadeDuration);
    bool away = false;
    Ticks t = ticks_from_seconds(random.uniform(0.5, 1.5));
    while (t + saccade < times.end) {
        away = !away;
        if (away)
            shifts.push_back({t, random.uniform(-3, 3), random.uniform(-2, 2)});
        else
            shifts.push_back({t, 0, 0});
        t += ticks_from_seconds(random.uniform(1.0, 2.0));
    }
    if (away) shifts.push_back({std::max(shifts.back().time + saccade, times.end - saccade), 0, 0});
    return shifts;
}

namespace {

// A word of the utterance: its letters [first, last] (indices into times.letters) and whether
// the script sets EYEBROW on any of them.
struct Word {
    std::size_t first = 0, last = 0;
    bool scripted_brows = false;
    FileLoc loc;
};

// A phrase: its words and the marks that end it ("" at the end of the utterance without any).
struct Phrase {
    std::vector<Word> words;
    std::string marks;
};

std::vector<Phrase> phrases_of(const Utterance& utterance) {
    std::vector<Phrase> phrases(1);
    std::size_t letter = 0;
    bool in_word = false;
    for (const Segment& s : utterance.segments) {
        if (s.kind == SegmentKind::Pause) {
            in_word = false;
            if (s.punctuation()) {
                phrases.back().marks = s.marks;
                phrases.emplace_back();
            }
            continue;
        }
        auto& words = phrases.back().words;
        if (!in_word) words.push_back({letter, letter, false, s.loc});
        in_word = true;
        words.back().last = letter++;
        if (s.state.level(LevelOverlay::Eyebrow) > 0) words.back().scripted_brows = true;
    }
    phrases.back().marks = utterance.final_marks;
    if (phrases.back().words.empty()) phrases.pop_back();
    return phrases;
}

}  // namespace

std::vector<BrowRaise> auto_brow_raises(const Utterance& utterance, const LetterTimes& times,
                                        const AnimationDesc& settings) {
    std::vector<BrowRaise> raises;
    if (!settings.automatic.eyebrows) return raises;
    Random random(settings.automatic.seed ^ 0x62726F7773ull);  // "brows"
    const Ticks rise = ticks_from_seconds(kBrowRiseSeconds);
    const Ticks fall = ticks_from_seconds(kBrowFallSeconds);
    for (const Phrase& phrase : phrases_of(utterance)) {
        const bool question = phrase.marks.find('?') != std::string::npos;
        const bool exclamation = phrase.marks.find('!') != std::string::npos;
        const bool statement = phrase.marks.empty() || phrase.marks.find('.') != std::string::npos;
        // Draw for every phrase, so one phrase's kind does not shift the next one's chance.
        const bool chosen = random.uniform(0, 1) < 0.5;
        const std::size_t n = phrase.words.size();
        const Word* word = nullptr;
        int level = kStressBrowLevel;
        if (question) {
            word = &phrase.words.back();
            level = kQuestionBrowLevel;
        } else if (exclamation || (statement && chosen)) {
            word = &phrase.words[n >= 2 ? n - 2 : 0];
        }
        if (!word || word->scripted_brows) continue;
        BrowRaise r;
        r.peak = times.letters[word->first].start;
        r.start = std::max<Ticks>(0, r.peak - rise);
        r.release = times.letters[word->last].end();
        r.end = std::min(times.end, r.release + fall);
        r.level = level;
        r.loc = word->loc;
        if (r.end <= r.release) continue;  // no time left to lower them again
        if (!raises.empty() && r.start < raises.back().end) continue;
        raises.push_back(r);
    }
    return raises;
}

double brow_raise_weight(const BrowRaise& r, Ticks t) {
    auto ease = [](double u) { return 0.5 - 0.5 * std::cos(std::numbers::pi * u); };
    if (t <= r.start || t >= r.end) return 0;
    if (t < r.peak)
        return ease(static_cast<double>(t - r.start) / static_cast<double>(r.peak - r.start));
    if (t <= r.release) return 1;
    return 1 - ease(static_cast<double>(t - r.release) / static_cast<double>(r.end - r.release));
}

void auto_gaze_at(const std::vector<GazeShift>& shifts, Ticks t, double& yaw, double& pitch) {
    yaw = pitch = 0;
    const Ticks saccade = ticks_from_seconds(kSaccadeDuration);
    double from_yaw = 0, from_pitch = 0;
    for (const GazeShift& s : shifts) {
        if (t < s.time) break;
        const double u =
            std::min(1.0, static_cast<double>(t - s.time) / static_cast<double>(saccade));
        yaw = from_yaw + (s.yaw_degrees - from_yaw) * u;
        pitch = from_pitch + (s.pitch_degrees - from_pitch) * u;
        from_yaw = s.yaw_degrees;
        from_pitch = s.pitch_degrees;
    }
}

}  // namespace yuz
