// server: the dashboard's page and its 3-D view, src/server/assets/index.html and view3d.js
// embedded at build time (dashboard.h serves them at / and /view3d.js).
#pragma once

namespace cogil {

const char* dashboard_page();
const char* dashboard_view3d();

}  // namespace cogil
