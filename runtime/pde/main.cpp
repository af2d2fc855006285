// pde2cpp - translates a Processing sketch (.pde tabs) to C++ against processing.h and
// pde/java.h. The build runs it for every sketch folder; --print shows the port.
//
//   pde2cpp --print sketches/pde/ambient        the readable port, on stdout
//   pde2cpp -o build/ambient.cpp sketches/pde/ambient
//
// Exit codes: 0 translated, 1 the sketch has errors (each on stderr with its file, line and
// column), 2 bad usage or an unreadable sketch.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "check.h"
#include "emit.h"
#include "lexer.h"
#include "parser.h"

namespace fs = std::filesystem;
using namespace pde2cpp;

namespace {

const char* kUsage =
    "usage: pde2cpp [--print] [-o FILE] [--name NAME] SKETCH | TAB.pde...\n"
    "  SKETCH     a sketch folder (Name/Name.pde and its other .pde tabs) or its main .pde file\n"
    "  TAB.pde... the tabs themselves, the main tab first (p3d_add_sketch() passes them so)\n"
    "  --print    write the readable C++ port to stdout (no #line directives, no line markers)\n"
    "  -o FILE    write the port the build compiles to FILE (rewritten only when it changes)\n"
    "  --name N   the sketch's name (default: the folder's, or the file's)\n"
    "The tabs are joined as Processing joins them: the main tab (Name.pde) first, then the others\n"
    "in alphabetical order. Errors name the .pde file, line and column; exit code 1.\n";

bool readFile(const fs::path& p, std::string& out) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  out = ss.str();
  if (out.size() >= 3 && out.compare(0, 3, "\xEF\xBB\xBF") == 0) out = out.substr(3);  // a BOM
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  bool print = false;
  std::string outPath, name, input;
  std::vector<std::string> extraTabs;
  for (int i = 1; i < argc; i++) {
    std::string a = argv[i];
    if (a == "--print") print = true;
    else if (a == "-o" && i + 1 < argc) outPath = argv[++i];
    else if (a == "--name" && i + 1 < argc) name = argv[++i];
    else if (a == "-h" || a == "--help") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "pde2cpp: unknown option %s\n%s", a.c_str(), kUsage);
      return 2;
    } else if (input.empty()) {
      input = a;
    } else if (a.size() > 4 && a.compare(a.size() - 4, 4, ".pde") == 0) {
      extraTabs.push_back(a);
    } else {
      std::fprintf(stderr, "pde2cpp: one sketch at a time (%s and %s)\n", input.c_str(), a.c_str());
      return 2;
    }
  }
  if (input.empty() || (!print && outPath.empty())) {
    std::fputs(kUsage, stderr);
    return 2;
  }

  // The tabs: Name.pde first, then the others alphabetically (Processing's order).
  fs::path in(input);
  std::error_code ec;
  fs::path folder = fs::is_directory(in, ec) ? in : in.parent_path();
  if (folder.empty()) folder = ".";
  std::string folderName = fs::absolute(folder, ec).lexically_normal().filename().string();
  if (folderName.empty()) folderName = fs::absolute(folder, ec).lexically_normal().parent_path().filename().string();
  fs::path mainTab;
  std::vector<fs::path> others;
  if (fs::is_directory(in, ec)) {
    mainTab = in / (folderName + ".pde");
  } else {
    mainTab = in;
  }
  if (!fs::exists(mainTab, ec)) {
    std::fprintf(stderr, "pde2cpp: %s: no %s.pde in it (a sketch folder holds its main tab, named as the folder)\n",
                 folder.string().c_str(), folderName.c_str());
    return 2;
  }
  bool wholeFolder = mainTab.stem().string() == folderName && extraTabs.empty();
  if (name.empty()) name = wholeFolder ? folderName : mainTab.stem().string();
  std::vector<std::string> javaTabs;
  if (wholeFolder) {
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
      if (!entry.is_regular_file()) continue;
      fs::path p = entry.path();
      if (p.extension() == ".pde" && p.filename() != mainTab.filename()) others.push_back(p);
      if (p.extension() == ".java")  // named as the .pde tabs' messages name theirs
        javaTabs.push_back(print ? p.filename().string() : fs::absolute(p, ec).lexically_normal().string());
    }
  }
  for (const std::string& t : extraTabs) others.push_back(t);
  std::sort(others.begin(), others.end(), [](const fs::path& a, const fs::path& b) { return a.filename() < b.filename(); });
  Sketch sketch;
  std::vector<fs::path> files = {mainTab};
  files.insert(files.end(), others.begin(), others.end());
  for (const fs::path& p : files) {
    Tab t;
    t.name = p.filename().string();
    t.path = fs::absolute(p, ec).lexically_normal().string();
    if (print) t.path = t.name;
    if (!readFile(p, t.text)) {
      std::fprintf(stderr, "pde2cpp: cannot read %s\n", p.string().c_str());
      return 2;
    }
    sketch.tabs.push_back(std::move(t));
  }
  Diagnostics diag(sketch.tabs);
  for (const std::string& j : javaTabs)
    std::fprintf(stderr,
                 "%s:1:1: error: a .java tab: the C++ port reads .pde tabs only; if it holds classes for the sketch, "
                 "rename it to .pde (without its package line and imports of processing.core)\n",
                 j.c_str());

  std::vector<Lexed> lexed;
  for (std::size_t i = 0; i < sketch.tabs.size(); i++) {
    lexed.push_back(lex(int(i), sketch.tabs[i].text, diag));
    parseTab(lexed.back(), sketch, diag);
  }
  decideMode(sketch, diag);
  Model model(sketch);
  if (!diag.failed()) {
    check(model, diag);
    if (!diag.failed()) computeEffects(model);
  }
  for (const std::string& m : diag.messages()) std::fputs(m.c_str(), stderr);
  if (diag.failed() || !javaTabs.empty()) {
    std::fprintf(stderr, "pde2cpp: %s: %d error%s; nothing written\n", name.c_str(), diag.errors() + int(javaTabs.size()),
                 diag.errors() + javaTabs.size() == 1 ? "" : "s");
    return 1;
  }
  EmitOptions opt;
  opt.print = print;
  opt.sketchName = name;
  std::string cpp = emit(model, lexed, opt);
  if (print && outPath.empty()) {
    std::fputs(cpp.c_str(), stdout);
    return 0;
  }
  std::string old;
  if (readFile(outPath, old) && old == cpp) return 0;  // unchanged: the build need not recompile
  if (fs::path(outPath).has_parent_path()) fs::create_directories(fs::path(outPath).parent_path(), ec);
  std::ofstream out(outPath, std::ios::binary);
  out << cpp;
  out.close();
  if (!out) {
    std::fprintf(stderr, "pde2cpp: cannot write %s\n", outPath.c_str());
    return 2;
  }
  return 0;
}
