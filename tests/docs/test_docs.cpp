// test_docs.cpp - the pages stay true: every command a page quotes runs and prints what the
// page says (both languages), every link inside the repository leads somewhere, the README stays
// a newcomer's page, each Japanese page keeps step with its English one, every Processing
// function a page names links to Processing's reference, and no file cites one outside the
// repository.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "markdown.h"

namespace {

using namespace p3ddocs;

// --- commands ---------------------------------------------------------------------------------

class Commands : public ::testing::TestWithParam<fs::path> {};

TEST_P(Commands, RunAndPrintWhatThePageSays) {
  const Page page = parse(GetParam());
  const fs::path dir = fs::temp_directory_path() / ("p3d-docs-" + std::to_string(::getpid()) + "-" +
                                                    std::to_string(std::hash<std::string>()(rel(page.path))));
  fs::remove_all(dir);
  fs::create_directories(dir);
  int ran = 0;
  for (const Command& c : commands(page)) {
    const std::string why = skipReason(c.text);
    if (!why.empty()) {
      std::printf("skipped %s:%d  %s  (%s)\n", rel(page.path).c_str(), c.line, c.text.c_str(), why.c_str());
      continue;
    }
    const RunResult r = run(c.text, dir);
    ran++;
    const std::string where = rel(page.path) + ":" + std::to_string(c.line) + "  $ " + c.text;
    if (c.hasOutput) {
      std::string want;
      for (const std::string& e : c.expected) want += e + "\n";
      EXPECT_TRUE(matches(r.output, c.expected)) << where << "\nthe page says:\n" << want << "it prints:\n" << r.output;
    } else {
      EXPECT_EQ(r.status, 0) << where << "\nexit status " << r.status << ", output:\n" << r.output;
    }
  }
  std::printf("%s: %d commands run\n", rel(page.path).c_str(), ran);
  fs::remove_all(dir);
}

std::string testName(const ::testing::TestParamInfo<fs::path>& info) {
  std::string s = rel(info.param);
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Pages, Commands, ::testing::ValuesIn(pages()), testName);

// The runner itself: a wrong output is caught, "..." elides, a skipped command says why.
TEST(CommandRunner, ComparesOutputsAndElisions) {
  EXPECT_TRUE(matches("a\nb\nc\n", {"a", "b", "c"}));
  EXPECT_FALSE(matches("a\nb\nc\n", {"a", "b"}));
  EXPECT_TRUE(matches("a\nb\nc\n", {"a", "..."}));
  EXPECT_TRUE(matches("a\nb\nc\nd\n", {"a", "...", "d"}));
  EXPECT_FALSE(matches("a\nb\nc\nd\n", {"a", "...", "c"}));
  EXPECT_TRUE(matches("x  \n", {"x"}));
  EXPECT_EQ(skipReason("./run.sh shininess"), "not a program of build/bin (a build, or a system command)");
  EXPECT_EQ(skipReason("build/bin/shininess"), "opens a window");
  EXPECT_EQ(skipReason("build/bin/shininess --headless --frames 1"), "");
  EXPECT_EQ(skipReason("env -u DISPLAY build/bin/shininess --frames 1"), "");
  EXPECT_NE(skipReason("build/bin/speed-vs-error --out r"), "");
  EXPECT_EQ(run("build/bin/brdf phong 0.9 10", fs::temp_directory_path()).output, "0.34867844\n");
}

// --- links ------------------------------------------------------------------------------------

// Pages other engineers are writing now: a link to them is checked once they exist.
const std::set<std::string> kPending = {"docs/architecture.md"};

TEST(Links, EveryFileAndAnchorInsideTheRepositoryExists) {
  std::map<fs::path, std::set<std::string>> anchorCache;
  int checked = 0;
  for (const fs::path& file : pages()) {
    const Page page = parse(file);
    for (size_t i = 0; i < page.prose.size(); i++) {
      for (const std::string& target : linkTargets(page.prose[i])) {
        if (target.rfind("http://", 0) == 0 || target.rfind("https://", 0) == 0 || target.rfind("mailto:", 0) == 0)
          continue;
        const std::string where = rel(file) + ":" + std::to_string(page.proseLine[i]) + " -> " + target;
        const size_t hash = target.find('#');
        const std::string pathPart = target.substr(0, hash);
        const std::string anchor = hash == std::string::npos ? "" : target.substr(hash + 1);
        const fs::path resolved = pathPart.empty() ? file : (file.parent_path() / pathPart).lexically_normal();
        const std::string relPath = fs::relative(resolved, sourceDir()).generic_string();
        EXPECT_NE(relPath.rfind("..", 0), 0u) << where << ": outside the repository";
        if (!fs::exists(resolved)) {
          if (kPending.count(relPath)) {
            std::printf("pending: %s (not written yet)\n", where.c_str());
            continue;
          }
          ADD_FAILURE() << where << ": no such file";
          continue;
        }
        checked++;
        if (anchor.empty()) continue;
        EXPECT_EQ(resolved.extension(), ".md") << where << ": an anchor into a file that is not a page";
        auto it = anchorCache.find(resolved);
        if (it == anchorCache.end()) it = anchorCache.emplace(resolved, anchors(parse(resolved))).first;
        EXPECT_TRUE(it->second.count(anchor)) << where << ": no heading with that anchor";
      }
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(Links, AnchorsAreGitHubs) {
  EXPECT_EQ(slug("Phong against Blinn"), "phong-against-blinn");
  EXPECT_EQ(slug("Why editing `fill` leaves `ambient` alone"), "why-editing-fill-leaves-ambient-alone");
  EXPECT_EQ(slug("Cook–Torrance's model (`COOK_TORRANCE`)"), "cooktorrances-model-cook_torrance");
  EXPECT_EQ(slug("Windows (WSL)"), "windows-wsl");
  EXPECT_EQ(slug("練習問題"), "練習問題");
  EXPECT_EQ(slug("解答（答え）"), "解答答え");
}

// --- the README -------------------------------------------------------------------------------

TEST(Readme, IsANewcomersPage) {
  const auto size = fs::file_size(sourceDir() / "README.md");
  EXPECT_LE(size, 10240u) << "README.md is " << size << " bytes: move details to docs/ (the README is a newcomer's page)";
}

// --- Japanese pages ---------------------------------------------------------------------------

// The English page a Japanese one translates: docs/ja/README.md is the README, docs/ja/X the
// page docs/X.
fs::path englishOf(const fs::path& ja) {
  const std::string r = rel(ja);
  const std::string tail = r.substr(std::string("docs/ja/").size());
  return tail == "README.md" ? sourceDir() / "README.md" : sourceDir() / "docs" / tail;
}

// A code block with its comments dropped: comments may be translated, commands may not.
std::vector<std::string> withoutComments(const CodeBlock& b) {
  std::vector<std::string> out;
  for (std::string l : b.lines) {
    if (b.info != "text" && b.info != "math") {
      const std::regex comment(b.info == "cpp" || b.info == "java" ? R"((^|\s)//.*$)" : R"((^|\s)#.*$)");
      l = std::regex_replace(l, comment, "");
    }
    while (!l.empty() && l.back() == ' ') l.pop_back();
    out.push_back(l);
  }
  return out;
}

// The numbers of a page's prose: those with a decimal point or two digits or more (small
// counts may be written as words in one language).
std::set<std::string> numbers(const Page& page) {
  std::set<std::string> out;
  const std::regex target(R"(\]\([^)]*\)|<[^>]*>|https?://\S+|^\s*\[[^\]]+\]:.*$)");
  const std::regex number(R"(\d+(?:\.\d+)?)");
  for (const std::string& line : page.prose) {
    const std::string s = std::regex_replace(line, target, " ");
    for (std::sregex_iterator m(s.begin(), s.end(), number), e; m != e; ++m) {
      const std::string n = m->str();
      if (n.find('.') != std::string::npos || n.size() >= 2) out.insert(n);
    }
  }
  return out;
}

std::string join(const std::set<std::string>& s) {
  std::string out;
  for (const std::string& x : s) out += x + " ";
  return out;
}

std::vector<fs::path> japanesePages() {
  std::vector<fs::path> out;
  for (const fs::path& p : pages())
    if (rel(p).rfind("docs/ja/", 0) == 0) out.push_back(p);
  return out;
}

TEST(Japanese, EveryEnglishPageOfTheCourseHasItsTranslation) {
  std::vector<std::string> required = {"README.md", "docs/glossary.md"};
  for (const auto& e : fs::directory_iterator(sourceDir() / "docs" / "shading"))
    if (e.path().extension() == ".md") required.push_back(rel(e.path()));
  for (const std::string& r : required) {
    if (r == "docs/glossary.md") {
      EXPECT_TRUE(fs::exists(sourceDir() / r)) << r << " (one page in both languages)";
      continue;
    }
    const fs::path ja = r == "README.md" ? sourceDir() / "docs/ja/README.md" : sourceDir() / "docs/ja" / r.substr(5);
    EXPECT_TRUE(fs::exists(ja)) << r << " has no Japanese page " << rel(ja);
  }
}

TEST(Japanese, PagesHaveTheSameSectionsCommandsAndNumbers) {
  const auto ja = japanesePages();
  ASSERT_FALSE(ja.empty());
  for (const fs::path& jp : ja) {
    const fs::path en = englishOf(jp);
    ASSERT_TRUE(fs::exists(en)) << rel(jp) << " translates " << rel(en) << ", which does not exist";
    const Page j = parse(jp), e = parse(en);
    const std::string pair = rel(jp) + " against " + rel(en);
    // Sections: the same headings at the same levels, in the same order.
    ASSERT_EQ(j.headings.size(), e.headings.size()) << pair << ": a different number of sections";
    for (size_t i = 0; i < j.headings.size(); i++)
      EXPECT_EQ(j.headings[i].level, e.headings[i].level)
          << pair << ": section " << i + 1 << " (" << j.headings[i].text << " / " << e.headings[i].text << ")";
    // Commands and code: every block the same but for its comments.
    ASSERT_EQ(j.blocks.size(), e.blocks.size()) << pair << ": a different number of code blocks";
    for (size_t i = 0; i < j.blocks.size(); i++)
      EXPECT_EQ(withoutComments(j.blocks[i]), withoutComments(e.blocks[i]))
          << pair << ": code block at line " << j.blocks[i].line << " / " << e.blocks[i].line;
    // Numbers.
    const auto nj = numbers(j), ne = numbers(e);
    std::set<std::string> onlyJ, onlyE;
    std::set_difference(nj.begin(), nj.end(), ne.begin(), ne.end(), std::inserter(onlyJ, onlyJ.end()));
    std::set_difference(ne.begin(), ne.end(), nj.begin(), nj.end(), std::inserter(onlyE, onlyE.end()));
    EXPECT_TRUE(onlyJ.empty() && onlyE.empty())
        << pair << ": numbers only in Japanese: " << join(onlyJ) << "; only in English: " << join(onlyE);
  }
}

// --- Processing's reference -------------------------------------------------------------------

// The Processing functions this runtime has (runtime/include/processing.h), by their names in
// Processing's reference (https://processing.org/reference/NAME_.html).
const std::set<std::string> kProcessingFunctions = {
    "ambient", "ambientLight", "applyMatrix", "background", "beginShape", "box", "camera", "colorMode",
    "constrain", "degrees", "directionalLight", "dist", "draw", "emissive", "endShape", "exit", "fill",
    "frameRate", "keyPressed", "keyReleased", "keyTyped", "lerp", "lightFalloff", "lightSpecular",
    "lights", "line", "loop", "mag", "map", "millis", "mouseDragged", "mouseMoved", "mousePressed",
    "mouseReleased", "noFill", "noLights", "noLoop", "noSmooth", "noStroke", "norm", "normal", "ortho",
    "perspective", "point", "pointLight", "popMatrix", "popStyle", "print", "println", "pushMatrix",
    "pushStyle", "radians", "random", "randomSeed", "redraw", "resetMatrix", "rotate", "rotateX",
    "rotateY", "rotateZ", "saveFrame", "scale", "setup", "shininess", "size", "smooth", "specular",
    "sphere", "sphereDetail", "spotLight", "sq", "stroke", "strokeCap", "strokeWeight", "text",
    "textAlign", "textAscent", "textDescent", "textLeading", "textSize", "textWidth", "translate",
    "vertex"};

// Pages other engineers own (their links are theirs to add): the porting guide (api, pde), the
// architecture (gl), the failure guarantees (hard).
bool ownedElsewhere(const std::string& r) {
  return r == "docs/porting-guide.md" || r == "docs/architecture.md" || r == "docs/failures.md";
}

TEST(ProcessingReference, EveryFunctionAPageNamesLinksToItsPage) {
  // `name(...)`: a call of a Processing function (a bare `name` may be a sketch's name).
  const std::regex named(R"(`([A-Za-z]+)\()");
  for (const fs::path& file : pages()) {
    const std::string r = rel(file);
    if (ownedElsewhere(r)) continue;
    const Page page = parse(file);
    std::string all;
    for (const std::string& l : page.prose) all += l + "\n";
    std::set<std::string> missing;
    for (std::sregex_iterator m(all.begin(), all.end(), named), e; m != e; ++m) {
      const std::string name = (*m)[1];
      if (kProcessingFunctions.count(name) &&
          all.find("https://processing.org/reference/" + name + "_.html") == std::string::npos)
        missing.insert(name);
    }
    EXPECT_TRUE(missing.empty()) << r << " names " << join(missing)
                                 << "without a link to https://processing.org/reference/NAME_.html";
  }
}

// --- citations --------------------------------------------------------------------------------

TEST(Citations, NoFileNamesAFileOutsideTheRepository) {
  // Written in pieces, so that this file does not match itself.
  const std::vector<std::string> patterns = {std::string("shared/") + "spec", std::string("/wo") + "rk/",
                                             std::string("spec ") + "\xC2\xA7", std::string("shading-math") + ".md",
                                             std::string("processing-p3d") + ".md"};
  const std::set<std::string> text = {".md", ".cpp", ".h", ".c", ".glsl", ".vert", ".frag", ".sh", ".py",
                                      ".txt", ".cmake", ".list", ".supp", ".events"};
  int files = 0;
  for (auto it = fs::recursive_directory_iterator(sourceDir()); it != fs::recursive_directory_iterator(); ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() && (name == ".git" || name.rfind("build", 0) == 0 || name == "third_party")) {
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file()) continue;
    if (!text.count(it->path().extension().string()) && name != "CMakeLists.txt" && name != "run") continue;
    files++;
    std::istringstream in(readFile(it->path()));
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      n++;
      for (const std::string& p : patterns)
        EXPECT_EQ(line.find(p), std::string::npos)
            << rel(it->path()) << ":" << n << " cites a file a reader of the repository cannot open: " << line;
    }
  }
  EXPECT_GT(files, 100);
}

}  // namespace
