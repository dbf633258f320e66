#include "config/paper_tables.hpp"

#include <limits>

#include "config/node.hpp"

namespace tras::config {
namespace {

PaperPlaneValues planeValues(const Node& n) {
  n.allowOnly({"rt", "st", "ov", "iae", "iac", "tv"});
  const auto get = [&](const char* k) {
    return n.has(k) ? n[k].number() : std::numeric_limits<double>::quiet_NaN();
  };
  return {get("rt"), get("st"), get("ov"), get("iae"), get("iac"), get("tv")};
}

}  // namespace

PaperTables loadPaperTables(const std::string& file) {
  const Node root = Node::loadFile(file);
  root.expectFormat("tras-paper-tables/1");
  root.allowOnly({"format", "source", "table3", "experiments"});
  if (root["format"].string() != "tras-paper-tables/1")
    root["format"].fail("expected tras-paper-tables/1");
  PaperTables t;
  t.file = file;
  if (root.has("source")) t.source = root["source"].string();
  const Node t3 = root["table3"];
  t3.allowOnly({"horizontal", "vertical"});
  for (int p = 0; p < 2; ++p) {
    const Node pl = t3[p == 0 ? "horizontal" : "vertical"];
    pl.allowOnly({"Q11", "R"});
    t.q11[p] = pl["Q11"].number();
    t.r[p] = pl["R"].number();
    if (!(t.q11[p] > 0) || !(t.r[p] > 0)) pl.fail("expected positive Q11 and R");
  }
  const Node ex = root["experiments"];
  if (!ex.isMap()) ex.fail("expected a map experiment: {controller: {horizontal, vertical}}");
  for (const auto& e : ex.raw()) {
    const std::string name = e.first.as<std::string>();
    const Node en = ex[name];
    if (!en.isMap()) en.fail("expected a map controller: {horizontal, vertical}");
    for (const auto& c : en.raw()) {
      const std::string ctl = c.first.as<std::string>();
      const Node cn = en[ctl];
      cn.allowOnly({"horizontal", "vertical"});
      t.experiments[name][ctl] = {planeValues(cn["horizontal"]), planeValues(cn["vertical"])};
    }
  }
  return t;
}

}  // namespace tras::config
