#pragma once
// The dashboard's script and style (src/report/dashboard.{js,css}), compiled in at build time.
namespace tras::report::detail {
extern const char* const kDashboardScript;
extern const char* const kDashboardStyle;
}  // namespace tras::report::detail
