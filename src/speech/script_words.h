#pragma once
// The words of a parsed script, as the synthesizer and the timing files see them: the script's
// letters in order (its number words included, as the script module spells digits), split into
// words at white space and punctuation; tags are not words and never split one. Letter k of the
// result is the script's k-th letter event, the timeline's k-th letter segment.

#include "script/script_events.h"
#include "speech/spoken_text.h"

namespace yuz {

SpokenText spoken_text_from_script(const ParsedScript& script);

}  // namespace yuz
