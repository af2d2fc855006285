// The runtime's failure paths (issue 21; the guarantees are listed in docs/failures.md): files
// written all or nothing, signals and dead processes leave no temporaries, inputs checked
// before they are read, events files as UTF-8, Processing's insertFrame rule, millis() as
// Java's (int), guarded handlers, the read-back that runs out of memory, the messages of
// the calls that used to do nothing silently, and ear clipping of any size.
#include <gtest/gtest.h>

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <climits>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <new>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/context.h"
#include "core/ear_clip.h"
#include "core/event_record.h"
#include "core/events_file.h"
#include "core/input_file.h"
#include "core/java_int.h"
#include "core/message.h"
#include "core/output_file.h"
#include "core/png_io.h"
#include "core/tessellate.h"
#include "main/guard.h"
#include "main/process_setup.h"
#include "processing.h"
#include "recording_renderer.h"

using namespace p3d;

namespace {

// A fresh directory under /tmp, removed (with what is left in it) at the end of the test.
struct TempDir {
  std::string path;
  TempDir() {
    char tmpl[] = "/tmp/p3d-failures-XXXXXX";
    path = ::mkdtemp(tmpl);
  }
  ~TempDir() { std::system(("rm -rf '" + path + "'").c_str()); }
  std::string operator/(const std::string& name) const { return path + "/" + name; }
  // Every entry, hidden ones included (a leftover temporary is hidden).
  std::set<std::string> entries() const {
    std::set<std::string> s;
    if (DIR* d = ::opendir(path.c_str())) {
      while (const dirent* e = ::readdir(d))
        if (std::string(e->d_name) != "." && std::string(e->d_name) != "..") s.insert(e->d_name);
      ::closedir(d);
    }
    return s;
  }
};

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

void spit(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

WriteBody text(const std::string& t) {
  return [t](std::FILE* f, std::string&) { return std::fwrite(t.data(), 1, t.size(), f) == t.size(); };
}

bool parse(const std::string& t, std::vector<ScheduledEvent>& ev, std::string& err) {
  return parseEvents(t, "ev.txt", ev, err);
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

// --- output files: complete or absent --------------------------------------------------------

TEST(OutputFile, WritesNewAndReplacesWholeKeepingTheMode) {
  TempDir d;
  std::string err;
  ASSERT_TRUE(writeFileWhole(d / "a.txt", text("one"), err)) << err;
  EXPECT_EQ(slurp(d / "a.txt"), "one");
  ::chmod((d / "a.txt").c_str(), 0640);
  for (bool unnamed : {true, false}) {
    ASSERT_TRUE(writeFileWhole(d / "a.txt", text(unnamed ? "two" : "three"), err, unnamed)) << err;
    EXPECT_EQ(slurp(d / "a.txt"), unnamed ? "two" : "three");
    struct stat st;
    ::stat((d / "a.txt").c_str(), &st);
    EXPECT_EQ(st.st_mode & 0777, 0640u);
  }
  EXPECT_EQ(d.entries(), (std::set<std::string>{"a.txt"}));  // no temporary left
}

TEST(OutputFile, AFailedBodyLeavesTheOldFileAndNoTemporary) {
  TempDir d;
  spit(d / "keep.png", "old");
  std::string err;
  for (bool unnamed : {true, false}) {
    auto failing = [](std::FILE* f, std::string& why) {
      std::fputs("half a picture", f);
      why = "PNG encoding failed: test";
      return false;
    };
    EXPECT_FALSE(writeFileWhole(d / "keep.png", failing, err, unnamed));
    EXPECT_EQ(err, "cannot write " + (d / "keep.png") + ": PNG encoding failed: test");
    EXPECT_EQ(slurp(d / "keep.png"), "old");
    EXPECT_EQ(d.entries(), (std::set<std::string>{"keep.png"}));
  }
}

TEST(OutputFile, RefusesReadOnlyAndDirectoriesFollowsLinksAndNamesTheCause) {
  TempDir d;
  std::string err;
  spit(d / "ro.png", "old");
  ::chmod((d / "ro.png").c_str(), 0444);
  EXPECT_FALSE(writeFileWhole(d / "ro.png", text("new"), err));
  EXPECT_TRUE(contains(err, "read-only")) << err;
  EXPECT_EQ(slurp(d / "ro.png"), "old");
  ::mkdir((d / "sub").c_str(), 0755);
  EXPECT_FALSE(writeFileWhole(d / "sub", text("x"), err));
  EXPECT_TRUE(contains(err, "is a directory")) << err;
  EXPECT_FALSE(writeFileWhole(d / "nodir/x.png", text("x"), err));
  EXPECT_EQ(err, "cannot write " + (d / "nodir/x.png") + ": No such file or directory");
  // A link is followed: the target gets the bytes, the link stays a link (also dangling).
  spit(d / "target.png", "old");
  ASSERT_EQ(::symlink("target.png", (d / "link.png").c_str()), 0);
  ASSERT_TRUE(writeFileWhole(d / "link.png", text("new"), err)) << err;
  EXPECT_EQ(slurp(d / "target.png"), "new");
  struct stat st;
  ::lstat((d / "link.png").c_str(), &st);
  EXPECT_TRUE(S_ISLNK(st.st_mode));
  ASSERT_EQ(::symlink("made.png", (d / "dangling.png").c_str()), 0);
  ASSERT_TRUE(writeFileWhole(d / "dangling.png", text("made"), err)) << err;
  EXPECT_EQ(slurp(d / "made.png"), "made");
  ASSERT_EQ(::symlink("loop2", (d / "loop1").c_str()), 0);
  ASSERT_EQ(::symlink("loop1", (d / "loop2").c_str()), 0);
  EXPECT_FALSE(writeFileWhole(d / "loop1", text("x"), err));
  EXPECT_TRUE(contains(err, "Too many levels of symbolic links")) << err;
  // A device is written in place, and its failure is named (ENOSPC), once.
  EXPECT_FALSE(writeFileWhole("/dev/full", text(std::string(100000, 'x')), err));
  EXPECT_EQ(err, "cannot write /dev/full: No space left on device");
  EXPECT_TRUE(writeFileWhole("/dev/null", text("x"), err)) << err;
}

TEST(OutputFile, PngToAFullDeviceIsOneMessageWithTheCause) {
  // Noise does not compress: the stream passes stdio's buffer while libpng writes rows, so the
  // write fails inside libpng and its error handler longjmps out (under ASan: nothing leaks,
  // no destructor is skipped). A flat picture fails at the final flush instead.
  for (bool noise : {true, false}) {
    Image img;
    img.width = img.height = 64;
    img.rgba.resize(64 * 64 * 4);
    uint32_t x = 12345;
    for (uint8_t& v : img.rgba) v = noise ? uint8_t((x = x * 1664525u + 1013904223u) >> 24) : 200;
    std::string err;
    EXPECT_FALSE(writePng("/dev/full", img, err));
    EXPECT_EQ(err, "cannot write /dev/full: No space left on device") << "noise " << noise;
  }
  std::string err;
  Image empty;
  EXPECT_FALSE(writePng("/dev/null", empty, err));
  EXPECT_TRUE(contains(err, "no pixels")) << err;
}

namespace {
// Runs `child` in a forked process (signal handlers as a sketch has them) and returns its
// wait status.
int inChild(const std::function<void()>& child) {
  std::fflush(nullptr);
  pid_t pid = ::fork();
  if (pid == 0) {
    setUpProcess();
    child();
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}
}  // namespace

TEST(OutputFile, TerminatingSignalsRemoveTheTemporaryAndEndByTheSignal) {
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    TempDir d;
    spit(d / "keep.png", "old");
    const std::string path = d / "keep.png";
    int status = inChild([&] {
      std::string err;
      writeFileWhole(path, [sig](std::FILE* f, std::string&) {
        std::fputs("half", f);
        std::fflush(f);
        ::kill(::getpid(), sig);  // mid-write, the temporary named (no O_TMPFILE)
        return true;
      }, err, /*unnamed=*/false);
    });
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "signal " << sig << " status " << status;
    EXPECT_EQ(d.entries(), (std::set<std::string>{"keep.png"})) << "signal " << sig;
    EXPECT_EQ(slurp(path), "old");
  }
}

TEST(OutputFile, AfterSigkillALaterWriteSweepsTheDeadProcesssTemporary) {
  TempDir d;
  spit(d / "keep.png", "old");
  const std::string path = d / "keep.png";
  // With O_TMPFILE the temporary has no name: a SIGKILL leaves nothing.
  int status = inChild([&] {
    std::string err;
    writeFileWhole(path, [](std::FILE*, std::string&) { return ::kill(::getpid(), SIGKILL), true; }, err);
  });
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  EXPECT_EQ(d.entries(), (std::set<std::string>{"keep.png"}));
  // A named one stays behind ...
  status = inChild([&] {
    std::string err;
    writeFileWhole(path, [](std::FILE*, std::string&) { return ::kill(::getpid(), SIGKILL), true; }, err, false);
  });
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  EXPECT_EQ(d.entries().size(), 2u);
  // ... until a later run writes into that directory: its process is gone, so it goes.
  std::string err;
  ASSERT_TRUE(writeFileWhole(d / "other.png", text("x"), err)) << err;
  EXPECT_EQ(d.entries(), (std::set<std::string>{"keep.png", "other.png"}));
  EXPECT_EQ(slurp(path), "old");
  // A live process's temporary is left alone.
  spit(d / (".x.png.p3d-tmp-" + std::to_string(::getppid()) + "-0"), "");
  EXPECT_EQ(sweepDeadTemporaries(d.path), 0);
}

TEST(OutputStream, ChecksEveryWrite) {
  std::string why;
  std::FILE* f = openOutputStream("/dev/full", why);
  ASSERT_TRUE(f) << why;
  EXPECT_FALSE(writeChecked(f, "line\n", why));
  EXPECT_EQ(why, "No space left on device");
  std::fclose(f);
  TempDir d;
  spit(d / "ro.log", "old");
  ::chmod((d / "ro.log").c_str(), 0444);
  EXPECT_EQ(openOutputStream(d / "ro.log", why), nullptr);
  EXPECT_TRUE(contains(why, "read-only"));
  EXPECT_EQ(openOutputStream(d.path, why), nullptr);
  EXPECT_TRUE(contains(why, "directory"));
}

// --- input files: what they must be, before they are read --------------------------------------

TEST(InputFile, OnlyRegularFilesPipesWhereAllowedAndTheNullDevice) {
  TempDir d;
  std::string t, why;
  EXPECT_FALSE(readInputFile(d.path, true, 1 << 20, t, why));
  EXPECT_EQ(why, "it is a directory");
  EXPECT_FALSE(readInputFile("/proc/self/mem", true, 1 << 20, t, why));  // regular, but EIO
  EXPECT_EQ(why, "Input/output error");
  EXPECT_FALSE(readInputFile("/dev/zero", true, 1 << 20, t, why));  // would never end
  EXPECT_TRUE(contains(why, "device")) << why;
  EXPECT_TRUE(readInputFile("/dev/null", true, 1 << 20, t, why)) << why;
  EXPECT_TRUE(t.empty());
  EXPECT_FALSE(readInputFile(d / "missing", true, 1 << 20, t, why));
  EXPECT_EQ(why, "No such file or directory");
  EXPECT_FALSE(readInputFile(d / std::string(300, 'x'), true, 1 << 20, t, why));
  EXPECT_EQ(why, "File name too long");
  spit(d / "big", std::string(3 << 20, 'x'));
  EXPECT_FALSE(readInputFile(d / "big", true, 2 << 20, t, why));
  EXPECT_TRUE(contains(why, "larger than 2 MB")) << why;
  // A FIFO: refused where a file is needed (without blocking), streamed where allowed.
  ASSERT_EQ(::mkfifo((d / "fifo").c_str(), 0644), 0);
  EXPECT_FALSE(isReadableRegularFile(d / "fifo", why));
  EXPECT_TRUE(contains(why, "FIFO")) << why;
  EXPECT_EQ(openInputFile(d / "fifo", false, why), -1);
  std::thread writer([&] { spit(d / "fifo", "1 key a\n"); });
  EXPECT_TRUE(readInputFile(d / "fifo", true, 1 << 20, t, why)) << why;
  writer.join();
  EXPECT_EQ(t, "1 key a\n");
}

TEST(EventsFile, LoadRefusesWhatIsNotAnEventsFileNamingIt) {
  std::vector<ScheduledEvent> ev;
  std::string err;
  EXPECT_FALSE(loadEvents("/", ev, err));
  EXPECT_EQ(err, "/: cannot read the events file: it is a directory");
  EXPECT_FALSE(loadEvents("/proc/self/mem", ev, err));
  EXPECT_EQ(err, "/proc/self/mem: cannot read the events file: Input/output error");
}

// --- events files are UTF-8 ---------------------------------------------------------------------

TEST(EventsFile, BomNulAndOtherBytesAreNamedByLineAndColumn) {
  std::vector<ScheduledEvent> ev;
  std::string err;
  EXPECT_FALSE(parse("\xEF\xBB\xBF" "1 mouse 10 10\n", ev, err));
  EXPECT_EQ(err.rfind("ev.txt:1: the file starts with a UTF-8 byte-order mark", 0), 0u) << err;
  EXPECT_FALSE(parse(std::string("1 key a\n1\0 mouse 10 10\n", 23), ev, err));
  EXPECT_EQ(err, "ev.txt:2: a NUL byte at column 2 (an events file is UTF-8 text)");
  EXPECT_FALSE(parse("# caf\xE9 (Latin-1)\n", ev, err));
  EXPECT_EQ(err, "ev.txt:1: not UTF-8: byte 0xE9 at column 6 (an events file is UTF-8 text)");
  EXPECT_FALSE(parse("1 key \xC3\n", ev, err));  // a truncated sequence
  EXPECT_TRUE(contains(err, "ev.txt:1: not UTF-8: byte 0xC3 at column 7")) << err;
  EXPECT_FALSE(parse("1 key \xED\xA0\x80\n", ev, err));  // a surrogate, encoded
  EXPECT_TRUE(contains(err, "not UTF-8")) << err;
  // CRLF line ends are fine.
  ASSERT_TRUE(parse("1 key a\r\n2 mouse 3 4\r\n", ev, err)) << err;
  EXPECT_EQ(ev.size(), 3u);
  EXPECT_EQ(ev[2].event.y, 4);
}

TEST(EventsFile, AKeyBeyondAsciiIsItsCharacterAndIsWrittenBack) {
  std::vector<ScheduledEvent> ev;
  std::string err;
  ASSERT_TRUE(parse("1 key \xC3\xA9\n2 keydown \xE2\x82\xAC\n", ev, err)) << err;  // é, €
  ASSERT_EQ(ev.size(), 3u);
  EXPECT_EQ(ev[0].event.key, 0xE9);
  EXPECT_EQ(ev[0].event.keyCode, 0);  // VK_UNDEFINED: the key depends on the layout
  EXPECT_EQ(ev[2].event.key, 0x20AC);
  // --record writes it back as the same line: the replay delivers the same key.
  EXPECT_EQ(EventRecorder::format(ev[0].event, 0, 0), "keydown \xC3\xA9");
  EXPECT_EQ(EventRecorder::format(ev[2].event, 0, 0), "keydown \xE2\x82\xAC");
  // A window's é on a layout where it has a keyCode: replayed with 0, and the line says so.
  InputEvent w = ev[0].event;
  w.keyCode = 50;
  EXPECT_EQ(EventRecorder::format(w, 0, 0), "keydown \xC3\xA9  # keyCode 50 in the window, 0 replayed");
  // Outside the BMP Processing's key (one UTF-16 unit) cannot hold it.
  EXPECT_FALSE(parse("1 key \xF0\x9F\x98\x80\n", ev, err));
  EXPECT_TRUE(contains(err, "outside the Basic Multilingual Plane")) << err;
  EXPECT_FALSE(parse("1 key \xC2\x85\n", ev, err));  // a C1 control character
  EXPECT_TRUE(contains(err, "unknown key")) << err;
}

TEST(EventsFile, NumbersPastTheirRangeNameTheRange) {
  std::vector<ScheduledEvent> ev;
  std::string err;
  for (const char* frame : {"9223372036854775807", "9223372036854775808", "99999999999999999999999", "100000001", "-1"}) {
    EXPECT_FALSE(parse(std::string(frame) + " key a\n", ev, err)) << frame;
    EXPECT_EQ(err, "ev.txt:1: frame " + std::string(frame) + " is out of range: frames are 0 to 100000000") << frame;
  }
  ASSERT_TRUE(parse("100000000 key a\n", ev, err)) << err;
  EXPECT_FALSE(parse("1x key a\n", ev, err));
  EXPECT_EQ(err, "ev.txt:1: expected a frame number (0 or more) first, got '1x'");
  EXPECT_FALSE(parse("1 mouse 9223372036854775808 0\n", ev, err));
  EXPECT_EQ(err, "ev.txt:1: mouse position '9223372036854775808 0' is out of range: -1000000 to 1000000");
}

// --- Processing's insertFrame rule ----------------------------------------------------------------

TEST(InsertFrame, AsPApplet) {
  EXPECT_EQ(insertFrame("out/f-####.png", 7), "out/f-0007.png");
  EXPECT_EQ(insertFrame("f-##.png", 12345), "f-12345.png");
  EXPECT_EQ(insertFrame("run#1/x.png", 3), "run#1/x.png");  // a lone '#' is left alone
  EXPECT_EQ(insertFrame("a#b.png", 3), "a#b.png");
  EXPECT_EQ(insertFrame("a#b#c.png", 3), "a003c.png");  // first to last '#', whatever lies between
  EXPECT_EQ(insertFrame("##/x-#.png", 5), "000005.png");  // (the span may hold a slash)
  EXPECT_FALSE(isFramePattern("run#1/x.png"));
  EXPECT_TRUE(isFramePattern("f-##.png"));
}

// --- millis() as Java's (int) of a long --------------------------------------------------------------

TEST(JavaMillis, WrapsAsJavasIntCast) {
  // JLS 5.1.3: (int) of a long keeps the low 32 bits.
  EXPECT_EQ(javaMillis(16.7), 16);
  EXPECT_EQ(javaMillis(2147483647.0), INT_MAX);
  EXPECT_EQ(javaMillis(2147483648.0), INT_MIN);
  EXPECT_EQ(javaMillis(3e9), int(3000000000LL - 4294967296LL));  // frameRate(0.001), frame 3000
  EXPECT_EQ(javaMillis(4294967296.0 + 5), 5);
  EXPECT_EQ(javaMillis(1e300), javaIntOfLong(9200000000000000000LL));  // no overflow anywhere
  EXPECT_EQ(javaMillis(NAN), 0);
  EXPECT_EQ(javaIntOfLong(-1), -1);
}

// --- guarded handlers ----------------------------------------------------------------------------

namespace {
void throwsRuntime() { throw std::runtime_error("bad key"); }
void throwsBadAlloc() { throw std::bad_alloc(); }
void throwsInt() { throw 7; }
}  // namespace

TEST(Guard, EveryHandlerIsGuardedAndNamed) {
  EXPECT_FALSE(guarded("t", "setup", throwsRuntime));
  EXPECT_FALSE(guarded("t", "draw", throwsBadAlloc));
  EXPECT_FALSE(guarded("t", "draw", throwsInt));
  EXPECT_TRUE(guarded("t", "draw", nullptr));
  fake::freshSketch();
  InputEvent e;
  ASSERT_TRUE(keyFromName("a", e.key, e.keyCode));
  e.type = EventType::KeyDown;
  ctx().callbacks.keyTyped = throwsRuntime;  // keyPressed is missing: keyTyped throws
  EXPECT_FALSE(guardedDeliver("t", e));
  EXPECT_STREQ(handlerBeingCalled(), "keyTyped");
  InputEvent m;
  m.type = EventType::MouseMove;
  ctx().callbacks.mouseMoved = throwsRuntime;
  EXPECT_FALSE(guardedDeliver("t", m));
  EXPECT_STREQ(handlerBeingCalled(), "mouseMoved");
  EXPECT_EQ(guardedMain("t", [] { throw std::bad_alloc(); return 0; }), 1);
}

// --- the read-back that does not fit in memory ----------------------------------------------------

namespace {
struct FailingReadBack : fake::RecordingRenderer {
  bool throws = true;
  bool readPixels(Image&) override {
    if (throws) throw std::bad_alloc();
    return false;
  }
};
}  // namespace

TEST(Save, AReadBackThatRunsOutOfMemoryIsAMessageAndNoFile) {
  TempDir d;
  for (bool throws : {true, false}) {
    fake::freshSketch();
    auto r = std::make_unique<FailingReadBack>();
    r->throws = throws;
    ctx().renderer = std::move(r);
    std::string err;
    EXPECT_FALSE(ctx().save(d / "big.png", err));
    EXPECT_TRUE(contains(err, "cannot write " + (d / "big.png") + ": ")) << err;
    EXPECT_TRUE(contains(err, throws ? "out of memory reading the 400x300 frame back" : "could not be read back")) << err;
  }
  EXPECT_TRUE(d.entries().empty());
}

// --- calls that did nothing silently now say so, once ----------------------------------------------

TEST(SilentNoOps, NonFiniteLightsAreIgnoredWithOneMessage) {
  auto* rec = fake::freshSketch();
  for (int frame = 0; frame < 3; frame++) {
    ambientLight(NAN, 10, 10);
    pointLight(255, 255, 255, INFINITY, 0, 0);
    spotLight(255, 255, 255, 0, 0, 100, 0, 0, -1, NAN, 2);
    directionalLight(NAN, 0, 0, 0, 0, -1);
    lightSpecular(NAN);
    sphere(10);
    ctx().endFrame();
    ctx().beginFrame();
  }
  for (const char* c : {"ambientLight", "pointLight", "spotLight", "directionalLight", "lightSpecular"})
    EXPECT_EQ(warnCount(std::string(c) + ":nonfinite"), 3) << c;  // counted every time, printed once
  ASSERT_FALSE(rec->draws.empty());
  EXPECT_EQ(rec->draws.back().lights.count, 0);  // none of them was added
  // Finite arguments that overflow once transformed: also ignored, with a message.
  fake::freshSketch();
  scale(1e30f);
  pointLight(255, 255, 255, 1e30f, 0, 0);
  EXPECT_EQ(warnCount("pointLight:overflow"), 1);
}

TEST(SilentNoOps, TransformsThatOverflowAreIgnoredWithOneMessage) {
  auto* rec = fake::freshSketch();
  translate(3e38f, 0, 0);
  translate(3e38f, 0, 0);  // inf: ignored
  translate(-3e38f, 0, 0);
  sphere(10);
  EXPECT_EQ(warnCount("translate:overflow"), 1);
  ASSERT_EQ(rec->draws.size(), 1u);
  const glm::mat4& m = rec->draws[0].modelview;
  for (int c = 0; c < 4; c++)
    for (int r = 0; r < 4; r++) EXPECT_TRUE(std::isfinite(m[c][r]));
  scale(1e30f);
  scale(1e30f);
  applyMatrix(1e30f, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
  EXPECT_EQ(warnCount("scale:overflow"), 1);
  EXPECT_EQ(warnCount("applyMatrix:overflow"), 1);
}

TEST(SilentNoOps, AShapeNeverEndedIsReportedOnce) {
  fake::freshSketch();
  for (int frame = 0; frame < 4; frame++) {
    beginShape();
    vertex(0, 0);
    vertex(10, 0);
    vertex(0, 10);
    ctx().endFrame();
    ctx().beginFrame();
  }
  EXPECT_EQ(warnCount("beginShape:unended"), 4);
  fake::freshSketch();
  beginShape();
  vertex(0, 0);
  endShape();
  ctx().endFrame();
  EXPECT_EQ(warnCount("beginShape:unended"), 0);
}

// --- ear clipping past 4,096 vertices -----------------------------------------------------------------

namespace {
// A star of k points: 2k vertices alternating radius R and r at angles i * pi / k. Its area
// is 2k triangles from the centre of (1/2) R r sin(pi / k) each: k R r sin(pi / k).
std::vector<glm::vec3> star(int k, double R, double r) {
  std::vector<glm::vec3> p;
  for (int i = 0; i < 2 * k; i++) {
    double a = i * M_PI / k, rad = i % 2 ? r : R;
    p.push_back({float(rad * std::cos(a)), float(rad * std::sin(a)), 0});
  }
  return p;
}
}  // namespace

TEST(Tessellate, ConcavePolygonsOfAnySizeAreEarClipped) {
  for (int k : {2500, 10000}) {  // 5,000 and 20,000 vertices (the fan took over past 4,096)
    auto p = star(k, 100, 40);
    std::vector<uint32_t> t = triangulatePolygon(p);
    ASSERT_EQ(t.size(), 3u * (p.size() - 2)) << k;
    double sum = 0;
    for (size_t i = 0; i < t.size(); i += 3) {
      const glm::dvec3 a(p[t[i]]), b(p[t[i + 1]]), c(p[t[i + 2]]);
      double area = ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)) / 2;
      ASSERT_GT(area, 0) << "triangle " << i / 3 << " wound against the polygon";
      sum += area;
    }
    const double expected = k * 100.0 * 40.0 * std::sin(M_PI / k);  // 12,566 for k = 2,500
    EXPECT_NEAR(sum, expected, 1e-6 * expected) << k;
  }
}
