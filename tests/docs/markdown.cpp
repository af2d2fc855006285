// markdown.cpp - see markdown.h.
#include "markdown.h"

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

namespace p3ddocs {

fs::path sourceDir() { return fs::path(P3D_SOURCE_DIR); }
fs::path binDir() { return fs::path(P3D_BIN_DIR); }

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string rel(const fs::path& path) { return fs::relative(path, sourceDir()).generic_string(); }

std::vector<fs::path> pages() {
  std::vector<fs::path> out = {sourceDir() / "README.md", sourceDir() / "examples" / "README.md"};
  for (const auto& e : fs::recursive_directory_iterator(sourceDir() / "docs"))
    if (e.is_regular_file() && e.path().extension() == ".md") out.push_back(e.path());
  std::sort(out.begin() + 2, out.end());
  return out;
}

namespace {

std::string trimRight(std::string s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.pop_back();
  return s;
}

size_t indentOf(const std::string& s) {
  size_t i = 0;
  while (i < s.size() && s[i] == ' ') i++;
  return i;
}

bool startsWith(const std::string& s, const std::string& p) { return s.compare(0, p.size(), p) == 0; }

}  // namespace

Page parse(const fs::path& path) {
  Page page;
  page.path = path;
  std::istringstream in(readFile(path));
  std::string raw;
  int n = 0;
  CodeBlock* open = nullptr;
  size_t fenceIndent = 0;
  while (std::getline(in, raw)) {
    n++;
    const std::string line = trimRight(raw);
    const size_t ind = indentOf(line);
    const std::string body = line.substr(ind);
    if (open) {
      if (startsWith(body, "```") && body.find_first_not_of('`') == std::string::npos) {
        open = nullptr;
        continue;
      }
      open->lines.push_back(indentOf(line) >= fenceIndent ? line.substr(fenceIndent) : body);
      continue;
    }
    if (startsWith(body, "```")) {
      page.blocks.push_back(CodeBlock{body.substr(body.find_first_not_of('`')), {}, n});
      open = &page.blocks.back();
      fenceIndent = ind;
      continue;
    }
    page.prose.push_back(line);
    page.proseLine.push_back(n);
    if (ind == 0 && startsWith(body, "#")) {
      size_t level = body.find_first_not_of('#');
      if (level != std::string::npos && level <= 6 && body[level] == ' ')
        page.headings.push_back(Heading{int(level), body.substr(level + 1), n});
    }
  }
  return page;
}

namespace {

// Decodes one UTF-8 code point at s[i], advancing i (a bad byte is returned as itself).
char32_t next(const std::string& s, size_t& i) {
  const unsigned char c = s[i];
  int len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 1;
  if (i + len > s.size()) len = 1;
  char32_t cp = len == 1 ? c : len == 2 ? (c & 0x1F) : len == 3 ? (c & 0x0F) : (c & 0x07);
  for (int k = 1; k < len; k++) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
  i += len;
  return cp;
}

// Punctuation and symbols GitHub drops from anchors (the ranges these docs can contain).
bool dropped(char32_t c) {
  if (c < 0x80) return !(std::isalnum(int(c)) || c == '-' || c == '_' || c == ' ');
  return (c >= 0xA0 && c <= 0xBF) || c == 0xD7 || c == 0xF7 || (c >= 0x2000 && c <= 0x2BFF) ||
         (c >= 0x3000 && c <= 0x303F) || c == 0x30FB || (c >= 0xFF01 && c <= 0xFF0F) ||
         (c >= 0xFF1A && c <= 0xFF20) || (c >= 0xFF3B && c <= 0xFF40) || (c >= 0xFF5B && c <= 0xFF65);
}

}  // namespace

std::string slug(const std::string& heading) {
  // Markdown in the heading: links keep their text, code spans their content.
  std::string text = std::regex_replace(heading, std::regex(R"(\[([^\]]*)\]\([^)]*\))"), "$1");
  std::string out;
  for (size_t i = 0; i < text.size();) {
    const size_t start = i;
    const char32_t c = next(text, i);
    if (dropped(c)) continue;
    if (c == ' ') out += '-';
    else if (c < 0x80) out += char(std::tolower(int(c)));
    else out += text.substr(start, i - start);
  }
  return out;
}

std::set<std::string> anchors(const Page& page) {
  std::set<std::string> out;
  std::map<std::string, int> seen;
  for (const Heading& h : page.headings) {
    std::string s = slug(h.text);
    const int k = seen[s]++;
    out.insert(k == 0 ? s : s + "-" + std::to_string(k));
  }
  const std::regex id(R"re(<a\s+(?:id|name)="([^"]+)")re");
  for (const std::string& line : page.prose)
    for (std::sregex_iterator m(line.begin(), line.end(), id), e; m != e; ++m) out.insert((*m)[1]);
  return out;
}

std::string withoutInlineCode(const std::string& line) {
  std::string out;
  bool inCode = false;
  for (char c : line) {
    if (c == '`') {
      inCode = !inCode;
      continue;
    }
    if (!inCode) out += c;
  }
  return out;
}

std::vector<std::string> linkTargets(const std::string& line) {
  const std::string s = withoutInlineCode(line);
  std::vector<std::string> out;
  static const std::regex inlineLink(R"re(\]\(([^)\s]+)(?:\s+"[^"]*")?\))re");
  static const std::regex refDef(R"(^\s*\[[^\]]+\]:\s*(\S+))");
  static const std::regex html(R"re((?:src|href)="([^"]+)")re");
  for (const std::regex* r : {&inlineLink, &refDef, &html})
    for (std::sregex_iterator m(s.begin(), s.end(), *r), e; m != e; ++m) out.push_back((*m)[1]);
  return out;
}

std::vector<Command> commands(const Page& page) {
  std::vector<Command> out;
  for (const CodeBlock& b : page.blocks) {
    const bool console = b.info == "console" ||
                         (b.info == "text" && !b.lines.empty() && startsWith(b.lines.front(), "$ "));
    const bool shell = b.info == "sh" || b.info == "bash" || b.info == "shell";
    if (console) {
      for (size_t i = 0; i < b.lines.size(); i++) {
        if (!startsWith(b.lines[i], "$ ")) continue;
        Command c{b.lines[i].substr(2), {}, true, b.line + 1 + int(i)};
        while (i + 1 < b.lines.size() && !startsWith(b.lines[i + 1], "$ ")) c.expected.push_back(b.lines[++i]);
        while (!c.expected.empty() && c.expected.back().empty()) c.expected.pop_back();
        out.push_back(c);
      }
    } else if (shell) {
      for (size_t i = 0; i < b.lines.size(); i++) {
        const std::string& l = b.lines[i];
        const size_t first = l.find_first_not_of(' ');
        if (first == std::string::npos || l[first] == '#') continue;
        out.push_back(Command{l, {}, false, b.line + 1 + int(i)});
      }
    }
  }
  return out;
}

namespace {

// The command without leading environment settings (VAR=value, env -u VAR).
std::string program(const std::string& command, bool& setsDisplay) {
  std::istringstream in(command);
  std::string word;
  setsDisplay = false;
  while (in >> word) {
    if (word == "env") continue;
    if (word == "-u") {
      in >> word;
      if (word == "DISPLAY") setsDisplay = true;
      continue;
    }
    if (word.find('=') != std::string::npos && word[0] != '-' && word[0] != '\'') {
      if (startsWith(word, "DISPLAY=")) setsDisplay = true;
      continue;
    }
    return word;
  }
  return "";
}

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

std::string skipReason(const std::string& command) {
  if (has(command, "speed-vs-error")) return "speed-vs-error: minutes of work, its times are not fixed";
  if (has(command, "--stats") || has(command, "bench")) return "prints timings";
  bool setsDisplay = false;
  const std::string prog = program(command, setsDisplay);
  if (prog == "mkdir" || prog == "printf") return "";
  if (!startsWith(prog, "build/bin/")) return "not a program of build/bin (a build, or a system command)";
  const std::string name = prog.substr(std::string("build/bin/").size());
  if (name == "brdf") return "";
  if (has(command, "--headless") || has(command, "--help") || setsDisplay) return "";
  return "opens a window";
}

RunResult run(const std::string& command, const fs::path& dir) {
  // build/bin/ at the start of a word is the program directory.
  std::string cmd = std::regex_replace(command, std::regex(R"((^|[\s;|&(=])build/bin/)"),
                                       "$1" + binDir().string() + "/");
  std::string quoted;
  for (char c : cmd) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  // Under the sanitizer run (.ci/run) leak checks are off for the pages' commands: a page may
  // show the EGL fallback, and Mesa's EGL driver keeps ~400 bytes until exit from frames
  // LeakSanitizer cannot name (the same rule as the EGL runs of tests/cli). ASan's other checks
  // stay on; leaks of the runtime itself are checked by every other test.
  const std::string full = "cd '" + dir.string() +
                           "' && ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0 bash -c '" +
                           quoted + "' 2>&1";
  RunResult r;
  FILE* p = popen(full.c_str(), "r");
  if (!p) {
    r.status = -1;
    return r;
  }
  std::array<char, 4096> buf;
  size_t got;
  while ((got = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), got);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

bool matches(const std::string& output, const std::vector<std::string>& expected) {
  std::vector<std::string> got;
  std::istringstream in(output);
  std::string line;
  while (std::getline(in, line)) got.push_back(trimRight(line));
  while (!got.empty() && got.back().empty()) got.pop_back();
  // Segments between "..." lines: the first must start the output, the last end it (unless the
  // expected output ends with "..."), each one after the previous.
  std::vector<std::vector<std::string>> segs(1);
  for (const std::string& e : expected) {
    if (trimRight(e) == "...") segs.emplace_back();
    else segs.back().push_back(trimRight(e));
  }
  const bool openStart = expected.size() > 0 && trimRight(expected.front()) == "...";
  const bool openEnd = expected.size() > 0 && trimRight(expected.back()) == "...";
  if (segs.size() == 1) return got == segs[0];
  size_t pos = 0;
  for (size_t k = 0; k < segs.size(); k++) {
    const auto& seg = segs[k];
    if (seg.empty()) continue;
    if (k == 0 && !openStart) {
      if (got.size() < seg.size() || !std::equal(seg.begin(), seg.end(), got.begin())) return false;
      pos = seg.size();
      continue;
    }
    if (k == segs.size() - 1 && !openEnd) {
      if (got.size() < pos + seg.size() || !std::equal(seg.begin(), seg.end(), got.end() - seg.size())) return false;
      return true;
    }
    auto it = std::search(got.begin() + pos, got.end(), seg.begin(), seg.end());
    if (it == got.end()) return false;
    pos = size_t(it - got.begin()) + seg.size();
  }
  return true;
}

}  // namespace p3ddocs
