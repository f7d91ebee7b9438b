// apps: the dashboard's HTML page (dashboard.h serves it at /).
#pragma once

namespace cogil {

const char* dashboard_page();

}  // namespace cogil
