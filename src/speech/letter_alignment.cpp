#include "speech/letter_alignment.h"

#include <fmt/format.h>

#include <cstdint>
#include <limits>
#include <optional>

#include "core/error.h"
#include "speech/phone_labels.h"
#include "script/letters.h"
#include "script/utf8.h"

namespace yuz {

namespace {

// Alignment costs, integers so that ties break the same way on every machine. A letter that
// meets a phone it can sound as costs nothing; ğ is usually silent, so skipping it is cheap;
// a phone the letter before it can also sound as (a long or repeated phone) is cheaper to
// absorb than an unrelated one; a doubled letter is spoken as one long phone, the second silent.
constexpr int kSubstitute = 25;
constexpr int kExtraLikeLetter = 5;
constexpr int kExtraOther = 15;
constexpr int kSilentSoftG = 2;
constexpr int kSilentLetter = 15;
constexpr int kSilentRepeat = 3;  // the second of a doubled letter, often spoken as one long phone

enum class Move : std::uint8_t { None, Match, Extra, Silent };

struct Phone {
    PhoneReading reading;
    Ticks start = 0, end = 0;
    std::string label;
};

bool can_sound_as(char32_t letter, const Phone& p) {
    return p.reading.letters.find(letter) != std::u32string::npos;
}

// Spans of timed letters; nullopt where a letter met no phone (or only zero-length ones).
struct Span {
    Ticks start = 0, end = 0;
    std::string phones;
};

// Gives each run of untimed letters a share of a timed neighbour: the one before in the same
// word if there is one (ğ lengthens the vowel before it), else the one after in the same word,
// else whichever exists. The donor keeps the part nearest to itself.
std::vector<LetterTiming> fill_untimed(const SpokenText& text,
                                       std::vector<std::optional<Span>> spans,
                                       const FileLoc& where) {
    const auto word = text.word_of_letters();
    const std::size_t n = spans.size();
    bool any = false;
    for (const auto& s : spans) any = any || s.has_value();
    if (n > 0 && !any)
        throw InputError(where, "no phone or word could be matched to the script's letters");

    std::size_t i = 0;
    while (i < n) {
        if (spans[i]) {
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j < n && !spans[j]) ++j;  // [i, j) untimed
        const bool has_before = i > 0;
        const bool has_after = j < n;
        bool from_before;
        if (has_before && word[i - 1] == word[i])
            from_before = true;
        else if (has_after && word[j] == word[j - 1])
            from_before = false;
        else
            from_before = has_before;
        const std::size_t donor = from_before ? i - 1 : j;
        const Span d = *spans[donor];
        const auto parts = static_cast<Ticks>(j - i + 1);
        const Ticks share = (d.end - d.start) / parts;
        if (from_before) {
            // donor keeps [start, end - k*share), the run takes the rest in order
            Ticks t = d.end - share * (parts - 1);
            spans[donor]->end = t;
            for (std::size_t k = i; k < j; ++k, t += share) spans[k] = Span{t, t + share, ""};
        } else {
            Ticks t = d.start;
            for (std::size_t k = i; k < j; ++k, t += share) spans[k] = Span{t, t + share, ""};
            spans[donor]->start = t;
        }
        i = j;
    }

    std::vector<LetterTiming> out;
    out.reserve(n);
    for (const auto& s : spans) out.push_back(LetterTiming{s->start, s->end - s->start, s->phones});
    return out;
}

std::u32string word_letters_of_label(std::string_view label) {
    std::u32string letters;
    if (const auto decoded = decode_utf8_strict(label)) {
        for (char32_t c : *decoded) {
            c = turkish_lowercase(c);
            if (is_turkish_letter(c)) letters.push_back(c);
        }
    }
    return letters;
}

}  // namespace

std::vector<LetterTiming> time_letters_from_phones(const SpokenText& text,
                                                   const std::vector<TimedLabel>& labels,
                                                   UnknownPhones unknown, const FileLoc& where) {
    std::vector<Phone> phones;
    for (const auto& l : labels) {
        PhoneReading r = read_phone_label(l.label);
        if (!r.known && unknown == UnknownPhones::Error) {
            throw InputError(l.loc,
                             fmt::format("'{}' is neither a phone (IPA or espeak-ng's Turkish "
                                         "phonemes), a pause, nor a word of the script",
                                         l.label));
        }
        if (r.silence) continue;
        phones.push_back(Phone{std::move(r), l.start, l.end, l.label});
    }

    const std::u32string letters = text.letters();
    const std::size_t n = letters.size(), m = phones.size();
    const std::size_t width = m + 1;
    std::vector<int> cost((n + 1) * width, std::numeric_limits<int>::max() / 2);
    std::vector<Move> move((n + 1) * width, Move::None);
    auto at = [width](std::size_t i, std::size_t j) { return i * width + j; };
    cost[at(0, 0)] = 0;
    for (std::size_t i = 0; i <= n; ++i) {
        for (std::size_t j = 0; j <= m; ++j) {
            if (i == 0 && j == 0) continue;
            int best = std::numeric_limits<int>::max();
            Move how = Move::None;
            if (i > 0 && j > 0) {
                const int c = cost[at(i - 1, j - 1)] +
                              (can_sound_as(letters[i - 1], phones[j - 1]) ? 0 : kSubstitute);
                if (c < best) best = c, how = Move::Match;
            }
            if (j > 0) {
                const char32_t owner = letters.empty() ? U'\0' : letters[i > 0 ? i - 1 : 0];
                const int c = cost[at(i, j - 1)] +
                              (can_sound_as(owner, phones[j - 1]) ? kExtraLikeLetter : kExtraOther);
                if (c < best) best = c, how = Move::Extra;
            }
            if (i > 0) {
                const char32_t l = letters[i - 1];
                const int silent = l == U'ğ'                         ? kSilentSoftG
                                   : (i >= 2 && letters[i - 2] == l) ? kSilentRepeat
                                                                     : kSilentLetter;
                const int c = cost[at(i - 1, j)] + silent;
                if (c < best) best = c, how = Move::Silent;
            }
            cost[at(i, j)] = best;
            move[at(i, j)] = how;
        }
    }

    // Walk back, handing each phone to its letter.
    std::vector<std::vector<std::size_t>> phones_of(n);
    for (std::size_t i = n, j = m; i > 0 || j > 0;) {
        switch (move[at(i, j)]) {
            case Move::Match:
                phones_of[i - 1].push_back(j - 1), --i, --j;
                break;
            case Move::Extra:
                if (n > 0) phones_of[i > 0 ? i - 1 : 0].push_back(j - 1);
                --j;
                break;
            case Move::Silent:
                --i;
                break;
            case Move::None:
                i = j = 0;
                break;
        }
    }

    std::vector<std::optional<Span>> spans(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (phones_of[i].empty()) continue;
        // collected backwards: the last element is the earliest phone
        Span s{phones[phones_of[i].back()].start, phones[phones_of[i].front()].end, ""};
        for (auto it = phones_of[i].rbegin(); it != phones_of[i].rend(); ++it) {
            if (!s.phones.empty()) s.phones += ' ';
            s.phones += phones[*it].label;
        }
        if (s.end > s.start) spans[i] = std::move(s);
    }
    return fill_untimed(text, std::move(spans), where);
}

bool labels_spell_words(const SpokenText& text, const std::vector<TimedLabel>& labels) {
    std::size_t w = 0;
    for (const auto& l : labels) {
        if (read_phone_label(l.label).silence) continue;
        if (w >= text.words.size() || word_letters_of_label(l.label) != text.words[w].letters)
            return false;
        ++w;
    }
    return w == text.words.size() && w > 0;
}

std::vector<LetterTiming> time_letters_from_words(const SpokenText& text,
                                                  const std::vector<TimedLabel>& labels,
                                                  const FileLoc& where) {
    std::vector<LetterTiming> out;
    std::size_t w = 0;
    for (const auto& l : labels) {
        if (read_phone_label(l.label).silence) continue;
        if (w >= text.words.size()) {
            throw InputError(l.loc, fmt::format("word '{}' after the script's last word", l.label));
        }
        const auto& letters = text.words[w].letters;
        if (word_letters_of_label(l.label) != letters) {
            throw InputError(l.loc, fmt::format("word '{}' where the script says '{}'", l.label,
                                                utf8_encode(letters)));
        }
        if (l.end - l.start < static_cast<Ticks>(letters.size())) {
            throw InputError(l.loc,
                             fmt::format("word '{}' is too short to time its letters", l.label));
        }
        // Vowels carry a syllable and last longer than consonants (weights 7 : 5).
        std::vector<Ticks> weight;
        Ticks total = 0;
        for (char32_t c : letters) total += weight.emplace_back(is_turkish_vowel(c) ? 7 : 5);
        Ticks sum = 0;
        const Ticks span = l.end - l.start;
        for (std::size_t k = 0; k < letters.size(); ++k) {
            const Ticks a = l.start + span * sum / total;
            sum += weight[k];
            const Ticks b = l.start + span * sum / total;
            out.push_back(LetterTiming{a, b - a, ""});
        }
        ++w;
    }
    if (w != text.words.size()) {
        throw InputError(
            where, fmt::format("the timing has {} words, the script {}", w, text.words.size()));
    }
    return out;
}

}  // namespace yuz
