// server: the experiments' figures (`make figures` writes them with matplotlib into out/figures)
// shown on the dashboard: GET /api/figures lists the PNG and SVG files of the folder `serve
// --figures DIR` names, GET /figures/<file> serves one.
#pragma once

#include <string>

#include "server/dashboard.h"

namespace cogil {

// {"figures": ["fig98.png", ...]} sorted by name; empty when no folder is given or it is missing.
Reply figure_list(const std::string& folder);
// One figure by its bare file name; 404 for anything else.
Reply figure_file(const std::string& folder, const std::string& name);

}  // namespace cogil
