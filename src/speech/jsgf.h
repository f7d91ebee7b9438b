// speech: the JSGF grammar of the spoken commands, generated from the language module's lexicon
// and sentence forms (eqs 54-64) so the parser and the recogniser accept the same sentences.
#pragma once

#include <string>
#include <vector>

namespace cogil {

// The grammar as JSGF text; its public rule is <command>, its words are dictionary spellings.
std::string command_jsgf();

// Every word of the grammar, each once, in dictionary spelling ("yoyo").
std::vector<std::string> grammar_words();

// Written word -> the pronunciation dictionary's spelling ("yo-yo" -> "yoyo"), and back.
std::string dictionary_spelling(const std::string& word);
std::string written_spelling(const std::string& word);

// A decoded hypothesis in written spelling: "play the yoyo" -> "play the yo-yo".
std::string written_text(const std::string& hypothesis);
// And back: "Play the yo-yo" -> "play the yoyo" (lower case, dictionary spelling).
std::string dictionary_text(const std::string& text);

}  // namespace cogil
