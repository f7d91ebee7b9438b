// server: the dashboard's page, src/server/assets/index.html embedded at build time (dashboard.h
// serves it at /).
#pragma once

namespace cogil {

const char* dashboard_page();

}  // namespace cogil
