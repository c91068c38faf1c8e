#include "speech/script_words.h"

#include <type_traits>
#include <variant>

#include "script/letters.h"
#include "script/utf8.h"

namespace yuz {

SpokenText spoken_text_from_script(const ParsedScript& script) {
    SpokenText out;
    bool in_word = false;
    for (const auto& event : script.events) {
        std::visit(
            [&](const auto& e) {
                using E = std::decay_t<decltype(e)>;
                if constexpr (std::is_same_v<E, LetterEvent>) {
                    if (!in_word) out.words.emplace_back();
                    in_word = true;
                    const auto letter = decode_utf8_strict(letter_utf8(e.letter));
                    out.words.back().letters += *letter;
                } else if constexpr (std::is_same_v<E, PauseEvent>) {
                    in_word = false;
                    if (e.punctuation != 0 && !out.words.empty())
                        out.words.back().punctuation.push_back(e.punctuation);
                }
            },
            event);
    }
    return out;
}

}  // namespace yuz
