// source.cpp - messages in the editors' form, with the line and a caret under the column.
#include "source.h"

namespace pde2cpp {
namespace {

std::string lineOf(const std::string& text, int line) {
  std::size_t at = 0;
  for (int l = 1; l < line && at != std::string::npos; l++) {
    at = text.find('\n', at);
    if (at != std::string::npos) at++;
  }
  if (at == std::string::npos || at > text.size()) return "";
  std::size_t end = text.find('\n', at);
  std::string s = text.substr(at, end == std::string::npos ? std::string::npos : end - at);
  if (!s.empty() && s.back() == '\r') s.pop_back();
  return s;
}

std::string format(const std::vector<Tab>& tabs, Pos at, const char* kind, const std::string& message) {
  const Tab* tab = at.tab >= 0 && std::size_t(at.tab) < tabs.size() ? &tabs[std::size_t(at.tab)] : nullptr;
  std::string s = (tab ? tab->path : std::string("sketch")) + ":" + std::to_string(at.line) + ":" +
                  std::to_string(at.col) + ": " + kind + ": " + message + "\n";
  if (tab && at.line > 0) {
    std::string text = lineOf(tab->text, at.line);
    // The caret goes under the column's character (tabs kept, so it lines up).
    std::string pad;
    int col = 1;
    for (std::size_t i = 0; i < text.size() && col < at.col; i++) {
      unsigned char c = static_cast<unsigned char>(text[i]);
      if ((c & 0xC0) == 0x80) continue;
      pad += c == '\t' ? '\t' : ' ';
      col++;
    }
    s += "  " + text + "\n  " + pad + "^\n";
  }
  return s;
}

}  // namespace

void Diagnostics::error(Pos at, const std::string& message) {
  // the same message twice on one line is one construct seen twice (its type, then its value)
  std::string key = std::to_string(at.tab) + ":" + std::to_string(at.line) + ":" + message;
  if (!seen_.insert(key).second) return;
  errors_++;
  messages_.push_back(format(tabs_, at, "error", message));
}

void Diagnostics::warning(Pos at, const std::string& message) {
  messages_.push_back(format(tabs_, at, "warning", message));
}

}  // namespace pde2cpp
