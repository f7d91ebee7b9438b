// learning: demonstrations recorded as CSV (t,x,y,z,grip) with their target in a JSON beside.
#pragma once

#include <string>

#include "core/json_field.h"
#include "core/types.h"

namespace cogil {

// Reads FILE.csv (one sample a line: t in s, the hand's x, y, z in cm in the robot base frame,
// grip 0 open / 1 closed; an optional header "t,x,y,z,grip", blank lines and '#' comments
// skipped) and the rest of the demonstration from `meta_path` (default: FILE.json), a
// CONTRACT.md demonstration without "samples". Every error is an InputError naming the file,
// the line and the column ("demo.csv:7: column 3 (y): 'abc' is not a number").
Demonstration read_demonstration_csv(const std::string& csv_path,
                                     const std::string& meta_path = "");

// The same from text already read; `where` names the CSV in errors, `meta_where` the JSON.
Demonstration parse_demonstration_csv(const std::string& csv_text, const std::string& where,
                                      const Json& meta, const std::string& meta_where);

}  // namespace cogil
