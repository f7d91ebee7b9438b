// server: the browser modules the 3-D view imports (three.js, urdf-loader), served from the
// folder the build installed them in with `npm ci` (src/server/web/package-lock.json).
#pragma once

#include <string>

#include "server/dashboard.h"

namespace cogil {

// The folder the build installed the modules in (build/src/server/web/node_modules), unless
// COGIL_WEB_MODULES names another.
std::string default_web_modules();

// GET /modules/<file>: a .js file under `root`; 404 for anything else (other types, "..").
Reply web_module(const std::string& root, const std::string& file);

}  // namespace cogil
