// Internal to src/export: the repository's docs/rig-bringup.md and docs/simulink-dilqrc.md as
// compiled-in text (generated at configure time from docs_text.cpp.in), for the README that
// `tras export` writes next to the gain files.
#pragma once

namespace tras::exporter::detail {

extern const char* const kRigBringupDoc;
extern const char* const kSimulinkDilqrcDoc;

}  // namespace tras::exporter::detail
