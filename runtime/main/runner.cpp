// runner.cpp - main(): options, the surface (backend and renderer: surface.h), and
// Processing's frame loop.
//
// Frame 0 runs setup(); every later frame delivers the queued input events (window events
// and --events lines for that frame), then runs draw() and shows the result. This is
// PApplet.handleDraw's order seen from the next frame: events are dequeued after one draw()
// and before the next.

// The sketch's callbacks are optional (weak) except draw(); the linker fills in null for any
// the sketch leaves out. Declared before processing.h so the weak attribute sticks.
// (processing.h renames the callbacks keyPressed() and mousePressed() to p3d_keyPressed() and
// p3d_mousePressed(), so that keyPressed and mousePressed can also be variables.)
__attribute__((weak)) void setup();
__attribute__((weak)) void p3d_keyPressed();
__attribute__((weak)) void keyReleased();
__attribute__((weak)) void keyTyped();
__attribute__((weak)) void p3d_mousePressed();
__attribute__((weak)) void mouseReleased();
__attribute__((weak)) void mouseMoved();
__attribute__((weak)) void mouseDragged();

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "../core/context.h"
#include "../core/event_record.h"
#include "../core/events_file.h"
#include "../core/input.h"
#include "../core/java_int.h"
#include "../core/message.h"
#include "../core/output_file.h"
#include "../core/text_layout.h"
#include "../platform/platform.h"
#include "guard.h"
#include "options.h"
#include "pacing.h"
#include "probe_view.h"
#include "process_setup.h"
#include "surface.h"
#include "processing.h"

namespace {

using Clock = std::chrono::steady_clock;
const Clock::time_point gProcessStart = Clock::now();  // static init: just after exec + loading

double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

std::string baseName(const char* argv0) {
  std::string s = argv0 ? argv0 : "sketch";
  size_t slash = s.find_last_of('/');
  return slash == std::string::npos ? s : s.substr(slash + 1);
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  size_t i = size_t(p * double(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

// The run; main() (at the end) guards it.
int runSketch(int argc, char** argv, const std::string& name) {
  using namespace p3d;

  Options opt;
  std::string error;
  if (!parseOptions(argc, argv, opt, error)) {
    std::fprintf(stderr, "%s: %s (see %s --help)\n", name.c_str(), error.c_str(), name.c_str());
    return 2;
  }
  if (opt.help) {
    std::fputs(usage(name).c_str(), stdout);
    return 0;
  }
  std::vector<ScheduledEvent> events;
  if (!opt.events.empty() && !loadEvents(opt.events, events, error)) {
    std::fprintf(stderr, "%s: %s\n", name.c_str(), error.c_str());
    return 2;
  }

  // Which backend and renderer (surface.h), from the flags and the environment, read once.
  if (!readEnvironment(opt, error)) {
    std::fprintf(stderr, "%s: %s\n", name.c_str(), error.c_str());
    return 2;
  }
  if (opt.font) setFontFile(*opt.font);
  Surface surface(opt, name);
  if (const int rc = surface.start(error); rc != 0) {
    if (rc == 2) std::fprintf(stderr, "%s: %s (see %s --help)\n", name.c_str(), error.c_str(), name.c_str());
    return rc;
  }
  bool headless = surface.headless();

  long frames = opt.frames;
  if (headless && frames < 0) frames = events.empty() ? 60 : std::max(1L, events.back().frame);
  std::string out = opt.out;
  if (headless && out.empty()) out = name + ".png";
  const bool outEveryFrame = isFramePattern(out);  // Processing's insertFrame rule (context.h)

  Context& c = ctx();
  c.sketchName = name;
  c.callbacks = {setup, draw, p3d_keyPressed, keyReleased, keyTyped,
                 p3d_mousePressed, mouseReleased, mouseMoved, mouseDragged};
  c.openSurface = [&](int w, int h, int samples) -> std::unique_ptr<Renderer> {
    auto r = surface.open(w, h, opt.samples > 0 ? opt.samples : samples);  // --samples beats smooth()
    headless = surface.headless();  // a window that failed fell back
    return r;
  };
  double virtualMs = 0;  // headless clock: exactly 1000/frameRate per frame
  c.millisSource = [&]() -> int {
    return javaMillis(headless ? virtualMs : msSince(gProcessStart));  // wraps as Java's (int)
  };

  if (opt.hasMouse) setInitialMouse(opt.mouseX, opt.mouseY);

  // --- live-window extras (issue 6): --record, --frame-log, the frame rate in the title ---
  EventRecorder recorder;
  if (!opt.record.empty() && !recorder.open(opt.record, error)) {
    std::fprintf(stderr, "%s: %s\n", name.c_str(), error.c_str());
    return 1;
  }
  std::FILE* frameLog = nullptr;
  if (!opt.frameLog.empty() && !(frameLog = openOutputStream(opt.frameLog, error))) {
    std::fprintf(stderr, "%s: --frame-log: cannot write %s: %s\n", name.c_str(), opt.frameLog.c_str(), error.c_str());
    return 1;
  }
  auto wallNs = []() {  // the system clock, as `date +%s%N` reads it
    return (long long)std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::system_clock::now().time_since_epoch()).count();
  };
  FramePacer pacer;
  Clock::time_point titleAt = Clock::now();
  // --- end of live-window extras ---

  // Frame 0: setup().
  frameCount = 0;
  bool failed = !guarded(name, "setup", c.callbacks.setup);
  c.openIfNeeded();
  if (!failed) {
    c.endFrame();
    surface.present(*c.renderer);  // the renderer draws; the platform side shows it
  }
  ProbeView probe(opt, name);  // --probe X,Y and F1 (probe_view.h)
  if (!failed && c.renderer) probe.attach(*c.renderer, ::width, ::height);
  virtualMs += 1000.0 / c.targetFps;  // the setup() frame takes one period too

  std::vector<double> frameMs;
  std::vector<double> stageMs[4];  // api, vertex, raster, resolve (--stats)
  double startupMs = -1;
  bool saveFailed = false;
  size_t nextEvent = 0;
  std::vector<InputEvent> queue;
  std::vector<size_t> saves;  // this tick's save events (indices into `events`), done after draw()
  FrameCounters lastCounters;
  // A write of the runtime's own (--out, an events save, --record, --frame-log) that fails
  // ends the run: one message naming the path, exit 1 (not one message per frame).
  auto saveTo = [&](const std::string& pattern) {
    std::string err;
    if (!c.save(pattern, err)) {
      notice(name + ": " + err);
      saveFailed = true;
    }
  };
  auto writeFailed = [&](const std::string& err) {
    notice(name + ": " + err);
    saveFailed = true;
  };
  // --probe: the numbers behind its pixels, with each frame --out saves (probe_view.h).
  auto printProbe = [&]() {
    std::string text = c.renderer ? probe.report(*c.renderer, frameCount) : "", why;
    if (!text.empty() && !writeChecked(stdout, text, why)) writeFailed("cannot write standard output: " + why);
  };

  long lastTick = 0;  // the last frame (of the events-file count) the loop began
  for (long tick = 1; !failed; tick++) {
    lastTick = tick;
    Clock::time_point frameStart = Clock::now();
    queue.clear();
    Platform* platform = surface.platform();
    if (platform) platform->poll(queue);
    const size_t fromWindow = queue.size();
    saves.clear();
    while (nextEvent < events.size() && events[nextEvent].frame <= tick) {
      const InputEvent& e = events[nextEvent++].event;
      if (e.type == EventType::Save) saves.push_back(nextEvent - 1);
      else queue.push_back(e);
    }
    for (size_t i = 0; i < queue.size(); i++) {
      InputEvent& e = queue[i];
      // A scripted press has no position: it happens where the mouse is.
      if (i >= fromWindow && e.type == EventType::MousePress) e.x = ::mouseX, e.y = ::mouseY;
      if (probe.consume(e, c.renderer.get())) continue;  // F1: the runtime's, never the sketch's
      if (recorder.isOpen() && !recorder.write(tick, e, error)) {
        writeFailed(error);
        break;
      }
      if (!guardedDeliver(name, e)) {
        failed = true;
        break;
      }
      if (c.exitRequested) break;
    }
    if (failed || saveFailed || c.exitRequested || (platform && platform->closeRequested())) break;

    // Processing always runs the first draw(), even after noLoop() in setup().
    bool drawNow = c.looping || c.redrawRequested || frameCount == 0;
    c.redrawRequested = false;
    if (drawNow) {
      frameCount++;
      Clock::time_point t0 = Clock::now();
      const long long startNs = frameLog ? wallNs() : 0;
      beforeDraw();
      if (c.renderer) probe.beforeFrame(*c.renderer, ::mouseX, ::mouseY);
      c.beginFrame();
      failed = !guarded(name, "draw", c.callbacks.draw);
      if (failed) break;
      lastCounters = c.renderer->counters;
      c.endFrame();
      surface.present(probe.view(*c.renderer));
      afterDraw();
      if (frameLog) {
        char line[160];
        std::snprintf(line, sizeof line, "frame=%d mouseX=%d mouseY=%d start_ns=%lld end_ns=%lld\n", frameCount,
                      ::mouseX, ::mouseY, startNs, wallNs());
        std::string why;
        if (!writeChecked(frameLog, line, why)) writeFailed("--frame-log: cannot write " + opt.frameLog + ": " + why);
      }
      if (opt.stats) {  // 40 bytes a frame: only when asked for
        const double ms = msSince(t0);
        const FrameCounters& k = c.renderer->counters;
        frameMs.push_back(ms);
        stageMs[0].push_back(ms - k.vertexMs - k.rasterMs - k.resolveMs);
        stageMs[1].push_back(k.vertexMs), stageMs[2].push_back(k.rasterMs), stageMs[3].push_back(k.resolveMs);
      }
      if (startupMs < 0) startupMs = msSince(gProcessStart);
      if (outEveryFrame) saveTo(out);
      if (outEveryFrame) printProbe();
    }
    // After this tick's draw(), or with none (noLoop()), the picture as it stands.
    for (size_t i = 0; i < saves.size() && !saveFailed; i++) saveTo(events[saves[i]].event.path);
    saves.clear();
    if (saveFailed) break;

    double periodMs = 1000.0 / c.targetFps;
    if (headless) {
      virtualMs += periodMs;
      c.frameTimeAvg = 0.95 * c.frameTimeAvg + 0.05 * (periodMs / 1000.0);
    } else {
      pacer.wait(periodMs);  // frames start on a grid of deadlines (pacing.h: no drift)
      c.frameTimeAvg = 0.95 * c.frameTimeAvg + 0.05 * (msSince(frameStart) / 1000.0);
      // The frame rate in the title, twice a second (a title change is an X round trip).
      if (msSince(titleAt) >= 500) {
        titleAt = Clock::now();
        char fps[32];
        std::snprintf(fps, sizeof fps, "%.1f fps", double(frameRate()));
        if (platform) platform->setTitle(name + " \u2014 " + fps);
      }
    }
    if (c.exitRequested) break;
    if (frames > 0 && tick >= frames) break;
  }

  if (!failed && !saveFailed && !out.empty() && !outEveryFrame) {
    saveTo(out);
    if (!saveFailed) notice(name + ": wrote " + out);
  }
  if (!failed && !outEveryFrame) printProbe();
  // An events-file save the run never reached (it ended first: --frames, exit(), ESC, the
  // window closed) is output lost: named, exit 1.
  std::vector<size_t> unreached = saves;  // taken this tick, not done: the run stopped first
  for (size_t i = nextEvent; i < events.size(); i++)
    if (events[i].event.type == EventType::Save) unreached.push_back(i);
  if (!unreached.empty() && !failed && !saveFailed) {
    const ScheduledEvent& first = events[unreached[0]];
    writeFailed(opt.events + ":" + std::to_string(first.line) + ": save " + first.event.path + " at frame " +
                std::to_string(first.frame) + " was not reached (the run ended at frame " + std::to_string(lastTick) +
                "); not written" +
                (unreached.size() > 1 ? " (nor " + std::to_string(unreached.size() - 1) + " later saves)" : ""));
  }
  // The runtime's lines on standard output are checked like any write ("> /dev/full").
  std::string text, why;
  auto addLine = [&text](const char* format, auto... args) {
    int n = std::snprintf(nullptr, 0, format, args...);
    std::string line(size_t(n > 0 ? n : 0), '\0');
    std::snprintf(line.data(), line.size() + 1, format, args...);
    text += line;
  };
  if (opt.stats)
    addLine("stats: frames=%zu startup_ms=%.1f median_ms=%.2f p90_ms=%.2f\n", frameMs.size(),
            startupMs < 0 ? 0.0 : startupMs, percentile(frameMs, 0.5), percentile(frameMs, 0.9));
  if (opt.stats)
    addLine("stages: api_ms=%.3f vertex_ms=%.3f raster_ms=%.3f resolve_ms=%.3f\n", percentile(stageMs[0], 0.5),
            percentile(stageMs[1], 0.5), percentile(stageMs[2], 0.5), percentile(stageMs[3], 0.5));
  // Which renderer ran (cpu or gl), on which backend, and the renderer's own words.
  if (opt.counters && c.renderer)
    addLine("counters: triangles=%ld draw_calls=%ld renderer=%s backend=\"%s\" device=\"%s\"\n",
            lastCounters.triangles, lastCounters.drawCalls, surface.rendererKind().c_str(),
            surface.backendName().c_str(), c.renderer->description().c_str());
  if (!text.empty() && !writeChecked(stdout, text, why)) writeFailed("cannot write standard output: " + why);
  if (!recorder.close(error)) writeFailed(error);
  if (frameLog && std::fclose(frameLog) != 0)
    writeFailed("--frame-log: cannot write " + opt.frameLog + ": " + std::strerror(errno));
  if (c.outputLost) saveFailed = true;  // a saveFrame() failed (its message was printed)
  c.renderer.reset();  // (before the surface: its GL objects need the context)
  return (failed || saveFailed) ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  p3d::setUpProcess();  // descriptors 0-2, the signals (process_setup.h): before anything opens a file
  const std::string name = baseName(argc > 0 ? argv[0] : nullptr);
  return p3d::guardedMain(name, [&]() { return runSketch(argc, argv, name); });
}
