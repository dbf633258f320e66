#include "report/document.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "util/file.hpp"

namespace tras::report {
namespace {
namespace fs = std::filesystem;

std::string slurp(const fs::path& file) {
  return util::tryReadFile(file.string()).value_or("");
}

std::string relative(const std::string& path, const std::string& dir) {
  std::error_code ec;
  const fs::path r = fs::relative(path, dir, ec);
  return ec || r.empty() ? path : r.generic_string();
}

/// A data: URI for a local image, "" if it cannot be read.
std::string dataUri(const fs::path& file) {
  const std::string ext = file.extension().string();
  const char* mime = ext == ".png"                       ? "image/png"
                     : ext == ".svg"                     ? "image/svg+xml"
                     : (ext == ".jpg" || ext == ".jpeg") ? "image/jpeg"
                                                         : nullptr;
  if (!mime || !fs::is_regular_file(file)) return "";
  return std::string("data:") + mime + ";base64," + base64(slurp(file));
}

/// Right-aligns cells that look numeric.
bool numeric(const std::string& s) {
  if (s.empty()) return false;
  int digits = 0;
  for (char c : s) {
    if (std::isdigit(static_cast<unsigned char>(c)))
      ++digits;
    else if (!std::strchr("+-.eE% *()", c) && !std::isalpha(static_cast<unsigned char>(c)))
      return false;
  }
  return digits > 0 && (std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '-' ||
                        s[0] == '+' || s[0] == '.');
}

std::string mdCell(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '|')
      o += "\\|";
    else if (c == '\n')
      o += ' ';
    else
      o += c;
  }
  return o.empty() ? " " : o;
}

const char* kCss = R"(
body{font-family:"DejaVu Sans",Helvetica,Arial,sans-serif;max-width:1100px;margin:1.5em auto;
padding:0 1em;color:#222;background:#fff;line-height:1.45}
h1{border-bottom:2px solid #1f77b4;padding-bottom:.2em}
h2{border-bottom:1px solid #ccc;padding-bottom:.15em;margin-top:1.6em}
table{border-collapse:collapse;margin:.6em 0 1em 0;font-size:.92em}
th,td{border:1px solid #bbb;padding:.25em .6em;overflow-wrap:anywhere}
th{background:#eef3f8}
td.num{text-align:right;font-variant-numeric:tabular-nums}
caption{caption-side:top;text-align:left;font-weight:bold;padding:.2em 0}
figure{margin:1em 0 1.6em 0}
figure img{max-width:100%;height:auto;border:1px solid #ddd}
figcaption{font-size:.9em;color:#444;margin-top:.3em}
code{background:#f4f4f4;padding:0 .2em;border-radius:3px}
pre{background:#f7f7f7;border:1px solid #ddd;padding:.6em;overflow-x:auto;font-size:.85em}
.note{background:#fff6d6;border-left:4px solid #e0b000;padding:.4em .8em}
details{margin:.4em 0}
nav ul{columns:2}
)";

}  // namespace

std::string htmlEscape(const std::string& s) {
  std::string o;
  o.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

std::string base64(const std::string& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string o;
  o.reserve((in.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) |
                       (static_cast<unsigned char>(in[i + 1]) << 8) |
                       static_cast<unsigned char>(in[i + 2]);
    o += t[(v >> 18) & 63], o += t[(v >> 12) & 63], o += t[(v >> 6) & 63], o += t[v & 63];
  }
  if (i + 1 == in.size()) {
    const unsigned v = static_cast<unsigned char>(in[i]) << 16;
    o += t[(v >> 18) & 63], o += t[(v >> 12) & 63], o += "==";
  } else if (i + 2 == in.size()) {
    const unsigned v =
        (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8);
    o += t[(v >> 18) & 63], o += t[(v >> 12) & 63], o += t[(v >> 6) & 63], o += '=';
  }
  return o;
}

std::string inlineHtml(const std::string& s, const std::string& dir) {
  std::string o;
  std::size_t i = 0;
  bool strong = false, em = false;
  while (i < s.size()) {
    const char c = s[i];
    if (c == '`') {
      const std::size_t e = s.find('`', i + 1);
      if (e != std::string::npos) {
        o += "<code>" + htmlEscape(s.substr(i + 1, e - i - 1)) + "</code>";
        i = e + 1;
        continue;
      }
    }
    if (c == '\\' && i + 1 < s.size() && std::ispunct(static_cast<unsigned char>(s[i + 1]))) {
      o += htmlEscape(std::string(1, s[i + 1]));
      i += 2;
      continue;
    }
    if (c == '*' && i + 1 < s.size() && s[i + 1] == '*') {
      const bool opens = !strong && s.find("**", i + 2) != std::string::npos;
      if (opens || strong) {
        o += strong ? "</strong>" : "<strong>";
        strong = !strong;
        i += 2;
        continue;
      }
    }
    if (c == '*' &&
        (em || (i + 1 < s.size() && s[i + 1] != ' ' && s.find('*', i + 1) != std::string::npos))) {
      o += em ? "</em>" : "<em>";
      em = !em;
      ++i;
      continue;
    }
    const bool image = c == '!' && i + 1 < s.size() && s[i + 1] == '[';
    if (c == '[' || image) {
      const std::size_t open = image ? i + 1 : i;
      const std::size_t close = s.find("](", open);
      const std::size_t end = close == std::string::npos ? close : s.find(')', close + 2);
      if (close != std::string::npos && end != std::string::npos) {
        const std::string text = s.substr(open + 1, close - open - 1);
        const std::string target = s.substr(close + 2, end - close - 2);
        if (image) {
          const bool local = target.find("://") == std::string::npos;
          const std::string uri = local ? dataUri(fs::path(dir) / target) : "";
          if (!uri.empty())
            o += "<img src=\"" + uri + "\" alt=\"" + htmlEscape(text) + "\">";
          else
            o += "[image: " + htmlEscape(text) + "]";
        } else {
          o += "<a href=\"" + htmlEscape(target) + "\">" + inlineHtml(text, dir) + "</a>";
        }
        i = end + 1;
        continue;
      }
    }
    o += htmlEscape(std::string(1, c));
    ++i;
  }
  if (em) o += "</em>";
  if (strong) o += "</strong>";
  return o;
}

Document::Block Document::make(Block::Kind kind, int level, const std::string& text) {
  Block b;
  b.kind = kind;
  b.level = level;
  b.text = text;
  return b;
}

void Document::heading(int level, const std::string& text) {
  blocks_.push_back(make(Block::Heading, level, text));
}
void Document::paragraph(const std::string& text) {
  blocks_.push_back(make(Block::Paragraph, 0, text));
}
void Document::bullets(const std::vector<std::string>& items) {
  Block b = make(Block::Bullets, 0, "");
  b.items = items;
  blocks_.push_back(b);
}
void Document::table(const std::vector<std::string>& header,
                     const std::vector<std::vector<std::string>>& rows,
                     const std::string& caption) {
  Block b = make(Block::Table, 0, "");
  b.items = header;
  b.rows = rows;
  b.caption = caption;
  blocks_.push_back(b);
}
void Document::figure(const FigureFile& f, const std::string& caption) {
  Block b = make(Block::Figure, 0, "");
  b.fig = f;
  b.caption = caption;
  blocks_.push_back(b);
}
void Document::code(const std::string& summary, const std::string& text) {
  Block b = make(Block::Code, 0, text);
  b.caption = summary;
  blocks_.push_back(b);
}
void Document::note(const std::string& text) {
  blocks_.push_back(make(Block::Note, 0, text));
}

std::string Document::toMarkdown(const std::string& marker) const {
  std::string o = marker + "\n\n";
  const std::string dir_hint;  // figures are linked relative to the run directory
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Block::Heading:
        o += std::string(b.level, '#') + " " + b.text + "\n\n";
        break;
      case Block::Paragraph:
        o += b.text + "\n\n";
        break;
      case Block::Bullets:
        for (const auto& it : b.items) o += "- " + it + "\n";
        o += "\n";
        break;
      case Block::Table: {
        if (!b.caption.empty()) o += "**" + b.caption + "**\n\n";
        o += "|";
        for (const auto& h : b.items) {
          o += ' ';
          o += mdCell(h);
          o += " |";
        }
        o += "\n|";
        for (std::size_t c = 0; c < b.items.size(); ++c) {
          std::size_t num = 0, all = 0;
          for (const auto& r : b.rows)
            if (c < r.size() && !r[c].empty()) ++all, num += numeric(r[c]);
          o += all > 0 && 2 * num > all ? "---:|" : "---|";
        }
        o += "\n";
        for (const auto& r : b.rows) {
          o += "|";
          for (std::size_t c = 0; c < b.items.size(); ++c) {
            o += ' ';
            o += mdCell(c < r.size() ? r[c] : std::string());
            o += " |";
          }
          o += "\n";
        }
        o += "\n";
        break;
      }
      case Block::Figure: {
        const FigureFile& f = b.fig;
        const std::string dir = fs::path(f.script).parent_path().parent_path().string();
        std::string png, svg;
        for (const auto& im : f.images) {
          if (fs::path(im).extension() == ".png") png = relative(im, dir);
          if (fs::path(im).extension() == ".svg") svg = relative(im, dir);
        }
        const std::string shown = !png.empty() ? png : svg;
        if (!shown.empty())
          o += "![" + f.title + "](" + shown + ")\n\n";
        else
          o += "*(figure \"" + f.title + "\" not drawn)*\n\n";
        o += "*" + b.caption + "* Files: ";
        if (!png.empty()) o += "[PNG](" + png + "), ";
        if (!svg.empty()) o += "[SVG](" + svg + "), ";
        o +=
            "[script](" + relative(f.script, dir) + "), [data](" + relative(f.data, dir) + ").\n\n";
        break;
      }
      case Block::Code:
        o += "<details><summary>" + b.caption + "</summary>\n\n```\n" + b.text;
        if (!b.text.empty() && b.text.back() != '\n') o += "\n";
        o += "```\n\n</details>\n\n";
        break;
      case Block::Note:
        o += "> **Note:** " + b.text + "\n\n";
        break;
    }
  }
  return o;
}

std::string Document::toHtml(const std::string& title, const std::string& run_dir) const {
  std::string o =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"generator\" content=\"tras report\">\n<title>" +
      htmlEscape(title) + "</title>\n<style>" + kCss + "</style>\n</head>\n<body>\n";
  // Contents: the level-2 headings.
  std::string nav;
  int id = 0;
  for (const Block& b : blocks_)
    if (b.kind == Block::Heading && b.level == 2)
      nav += "<li><a href=\"#s" + std::to_string(++id) + "\">" + inlineHtml(b.text, run_dir) +
             "</a></li>\n";
  id = 0;
  bool nav_done = false;
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Block::Heading: {
        const std::string h = "h" + std::to_string(std::clamp(b.level, 1, 6));
        std::string attr;
        if (b.level == 2) attr = " id=\"s" + std::to_string(++id) + "\"";
        if (b.level == 2 && !nav_done && !nav.empty()) {
          o += "<nav><strong>Contents</strong>\n<ul>\n" + nav + "</ul></nav>\n";
          nav_done = true;
        }
        o += "<" + h + attr + ">" + inlineHtml(b.text, run_dir) + "</" + h + ">\n";
        break;
      }
      case Block::Paragraph:
        o += "<p>" + inlineHtml(b.text, run_dir) + "</p>\n";
        break;
      case Block::Bullets:
        o += "<ul>\n";
        for (const auto& it : b.items) o += "<li>" + inlineHtml(it, run_dir) + "</li>\n";
        o += "</ul>\n";
        break;
      case Block::Table:
        o += "<table>\n";
        if (!b.caption.empty()) o += "<caption>" + inlineHtml(b.caption, run_dir) + "</caption>\n";
        o += "<thead><tr>";
        for (const auto& h : b.items) o += "<th>" + inlineHtml(h, run_dir) + "</th>";
        o += "</tr></thead>\n<tbody>\n";
        for (const auto& r : b.rows) {
          o += "<tr>";
          for (std::size_t c = 0; c < b.items.size(); ++c) {
            const std::string v = c < r.size() ? r[c] : "";
            o += std::string(numeric(v) ? "<td class=\"num\">" : "<td>") + inlineHtml(v, run_dir) +
                 "</td>";
          }
          o += "</tr>\n";
        }
        o += "</tbody>\n</table>\n";
        break;
      case Block::Figure: {
        const FigureFile& f = b.fig;
        std::string uri;
        for (const char* ext : {".png", ".svg"})
          for (const auto& im : f.images)
            if (uri.empty() && fs::path(im).extension() == ext) uri = dataUri(im);
        o += "<figure>\n";
        if (!uri.empty())
          o += "<img src=\"" + uri + "\" alt=\"" + htmlEscape(f.title) + "\">\n";
        else
          o += "<p class=\"note\">Figure \"" + htmlEscape(f.title) +
               "\" was not drawn; its gnuplot script is <code>" +
               htmlEscape(relative(f.script, run_dir)) + "</code>.</p>\n";
        o += "<figcaption>" + inlineHtml(b.caption, run_dir) + " Script <code>" +
             htmlEscape(relative(f.script, run_dir)) + "</code>, data <code>" +
             htmlEscape(relative(f.data, run_dir)) + "</code>.</figcaption>\n</figure>\n";
        break;
      }
      case Block::Code:
        o += "<details><summary>" + inlineHtml(b.caption, run_dir) + "</summary>\n<pre>" +
             htmlEscape(b.text) + "</pre>\n</details>\n";
        break;
      case Block::Note:
        o += "<p class=\"note\"><strong>Note:</strong> " + inlineHtml(b.text, run_dir) + "</p>\n";
        break;
    }
  }
  o += "</body>\n</html>\n";
  return o;
}

}  // namespace tras::report
