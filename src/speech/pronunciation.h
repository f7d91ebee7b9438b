// speech: pronunciations of the grammar's words in accents of English that the dictionary
// (CMUdict, General American) does not spell: each word's entries, and the variants that regular
// differences from General American give (README "Speech", accent variants).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace cogil {

// The differences, each a rewrite of a General American pronunciation (ARPAbet phones without
// stress, as CMUdict-en-us spells them):
//  - lot: the LOT vowel rounded (England, Scotland, Ireland, Australia: "box" /bɒks/): AA -> AO
//    where the word is spelled with an "o";
//  - bath: the BATH vowel broad (southern England: "grasp" /ɡrɑːsp/): AE -> AA before S, F or
//    TH and then a consonant or the word's end.
// Chosen on the held-out and calibration voices (README): dropping post-vocalic r (ER -> AH)
// and TH -> T, DH -> D were tried there too and lost commands.
enum class AccentRule { lot, bath };
inline constexpr AccentRule kAccentRules[] = {AccentRule::lot, AccentRule::bath};

// `phones` rewritten by `rule` (the same phones where it does not apply).
std::vector<std::string> apply_accent_rule(AccentRule rule, std::string_view spelling,
                                           const std::vector<std::string>& phones);

// Every pronunciation that a subset of the rules makes of `phones`, `phones` first, without
// repeats.
std::vector<std::vector<std::string>> accent_variants(std::string_view spelling,
                                                      const std::vector<std::string>& phones);

// The word an entry of the dictionary spells: "the(2)" -> "the".
std::string_view dictionary_word(std::string_view entry);

// The dictionary lines ("the(2) DH IY") of `words` in `dictionary` (CMUdict's text), in the
// dictionary's order and as it writes them, each word's variants (with `accents`) after its own
// entries and numbered on from the highest of them ("box(2) B AO K S"). The words the dictionary
// lacks are left out.
std::string grammar_dictionary(const std::string& dictionary, const std::vector<std::string>& words,
                               bool accents);

}  // namespace cogil
