#pragma once
// The report as a list of blocks, rendered once as Markdown (report.md, figures linked) and once
// as self-contained HTML (report.html: figures embedded as data URIs, no external references).
// Tables and text come from run data (src/results); nothing Markdown is parsed back.
#include <string>
#include <vector>

#include "report/report.hpp"

namespace tras::report {

class Document {
 public:
  /// Text arguments are Markdown inline text (`code`, **bold**, [link](to)).
  void heading(int level, const std::string& text);
  void paragraph(const std::string& text);
  void bullets(const std::vector<std::string>& items);
  void table(const std::vector<std::string>& header,
             const std::vector<std::vector<std::string>>& rows, const std::string& caption = "");
  /// A drawn (or, without gnuplot, only scripted) figure; paths relative to the run directory.
  void figure(const FigureFile& f, const std::string& caption);
  /// A file's text, collapsed in HTML.
  void code(const std::string& summary, const std::string& text);
  void note(const std::string& text);

  /// Markdown; `marker` is the first line (an HTML comment).
  std::string toMarkdown(const std::string& marker) const;
  /// HTML with figures read from `run_dir` and embedded.
  std::string toHtml(const std::string& title, const std::string& run_dir) const;

 private:
  struct Block {
    enum Kind { Heading, Paragraph, Bullets, Table, Figure, Code, Note } kind = Paragraph;
    int level = 0;
    std::string text, caption;
    std::vector<std::string> items;
    std::vector<std::vector<std::string>> rows;
    FigureFile fig;
  };
  static Block make(Block::Kind kind, int level, const std::string& text);
  std::vector<Block> blocks_;
};

/// The blocks' inline text (`code`, **bold**, *italic*, [link](to), ![image](local)) to HTML,
/// escaped; local images are embedded from `dir`. Only the report's own text is rendered: no
/// Markdown file is read back.
std::string inlineHtml(const std::string& s, const std::string& dir);
std::string htmlEscape(const std::string& s);
std::string base64(const std::string& bytes);

}  // namespace tras::report
