// markdown.h - the little of Markdown the docs tests need: the pages of the repository, their
// fenced code blocks, headings and GitHub's anchors for them, links, and running the commands
// a page quotes. Shared by test_docs.cpp and test_exercises.cpp.
#pragma once
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace p3ddocs {

namespace fs = std::filesystem;

// The source tree and the directory of the built programs (CMake passes both).
fs::path sourceDir();
fs::path binDir();

std::string readFile(const fs::path& path);
// The path relative to the source tree, for messages ("docs/shading/phong.md").
std::string rel(const fs::path& path);

// Every Markdown page of the repository: README.md, examples/README.md, docs/**/*.md.
std::vector<fs::path> pages();

struct CodeBlock {
  std::string info;                // the fence's info string: "console", "sh", "cpp", ...
  std::vector<std::string> lines;  // the content, the fence's indentation removed
  int line = 0;                    // where the fence opens (1-based)
};
struct Heading {
  int level = 0;
  std::string text;
  int line = 0;
};
struct Page {
  fs::path path;
  std::vector<CodeBlock> blocks;
  std::vector<Heading> headings;
  std::vector<std::string> prose;  // the lines outside code blocks, with their numbers implied
  std::vector<int> proseLine;
};
Page parse(const fs::path& path);

// GitHub's anchor for a heading: lower case, punctuation and symbols dropped, spaces to '-'.
std::string slug(const std::string& heading);
// The anchors of a page (duplicates numbered -1, -2 as GitHub does; explicit <a id>s too).
std::set<std::string> anchors(const Page& page);

// A prose line with its inline code spans (`...`) removed.
std::string withoutInlineCode(const std::string& line);
// The link targets of a prose line: [text](target), ![alt](target), [ref]: target, src="",
// href="". Inline code is not searched.
std::vector<std::string> linkTargets(const std::string& line);

// One command a page quotes, what it should print and where it is.
struct Command {
  std::string text;                   // the command line, as on the page
  std::vector<std::string> expected;  // the lines shown after it ("..." matches any lines)
  bool hasOutput = false;             // from a console block (its output is compared)
  int line = 0;
};
// The commands of a page: every "$ " line of a console block (or of a text block that
// starts with one), and every line of an sh / bash block.
std::vector<Command> commands(const Page& page);

// Why a command is not run, or "" when it is run. Builds, windows, timings and
// speed-vs-error are not run, as their output is not fixed.
std::string skipReason(const std::string& command);

struct RunResult {
  int status = 0;
  std::string output;  // stdout and stderr together
};
// Runs a command in `dir` with bash, build/bin/ replaced by the real program directory.
RunResult run(const std::string& command, const fs::path& dir);

// Whether `output` (split in lines, trailing spaces dropped) is what `expected` shows.
bool matches(const std::string& output, const std::vector<std::string>& expected);

}  // namespace p3ddocs
