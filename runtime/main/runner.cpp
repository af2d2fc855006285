// runner.cpp - main(): options, the surface (backend and renderer: surface.h), and
// Processing's frame loop.
//
// Frame 0 runs setup(); every later frame delivers the queued input events (window events
// and --events lines for that frame), then runs draw() and shows the result. This is
// PApplet.handleDraw's order seen from the next frame: events are dequeued after one draw()
// and before the next.

// The sketch's callbacks are optional (weak) except draw(); the linker fills in null for any
// the sketch leaves out. Declared before processing.h so the weak attribute sticks.
__attribute__((weak)) void setup();
__attribute__((weak)) void keyPressed();
__attribute__((weak)) void keyReleased();
__attribute__((weak)) void keyTyped();
__attribute__((weak)) void mousePressed();
__attribute__((weak)) void mouseReleased();
__attribute__((weak)) void mouseMoved();
__attribute__((weak)) void mouseDragged();

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "../core/context.h"
#include "../core/event_record.h"
#include "../core/events_file.h"
#include "../core/input.h"
#include "../core/message.h"
#include "../core/text_layout.h"
#include "../platform/platform.h"
#include "options.h"
#include "pacing.h"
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

// Runs a sketch callback; an exception ends the sketch with a message (exit code 1).
bool guarded(const char* what, void (*fn)(), const std::string& name) {
  if (!fn) return true;
  try {
    fn();
    return true;
  } catch (const std::exception& e) {
    p3d::notice(name + ": " + what + "() threw an exception: " + e.what() + "; stopping");
  } catch (...) {
    p3d::notice(name + ": " + what + "() threw an exception; stopping");
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace p3d;
  const std::string name = baseName(argc > 0 ? argv[0] : nullptr);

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
  if (!surface.start(error)) {
    std::fprintf(stderr, "%s: %s (see %s --help)\n", name.c_str(), error.c_str(), name.c_str());
    return 2;
  }
  bool headless = surface.headless();

  long frames = opt.frames;
  if (headless && frames < 0) frames = events.empty() ? 60 : std::max(1L, events.back().frame);
  std::string out = opt.out;
  if (headless && out.empty()) out = name + ".png";
  const bool outEveryFrame = out.find('#') != std::string::npos;

  Context& c = ctx();
  c.sketchName = name;
  c.callbacks = {setup, draw, keyPressed, keyReleased, keyTyped,
                 mousePressed, mouseReleased, mouseMoved, mouseDragged};
  c.openSurface = [&](int w, int h, int samples) -> std::unique_ptr<Renderer> {
    auto r = surface.open(w, h, opt.samples > 0 ? opt.samples : samples);  // --samples beats smooth()
    headless = surface.headless();  // a window that failed fell back
    return r;
  };
  double virtualMs = 0;  // headless clock: exactly 1000/frameRate per frame
  c.millisSource = [&]() -> int {
    return headless ? int(virtualMs) : int(msSince(gProcessStart));
  };

  if (opt.hasMouse) setInitialMouse(opt.mouseX, opt.mouseY);

  // --- live-window extras (issue 6): --record, --frame-log, the frame rate in the title ---
  EventRecorder recorder;
  if (!opt.record.empty() && !recorder.open(opt.record, error)) {
    std::fprintf(stderr, "%s: %s\n", name.c_str(), error.c_str());
    return 1;
  }
  std::FILE* frameLog = nullptr;
  if (!opt.frameLog.empty() && !(frameLog = std::fopen(opt.frameLog.c_str(), "w"))) {
    std::fprintf(stderr, "%s: --frame-log: cannot write %s\n", name.c_str(), opt.frameLog.c_str());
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
  bool failed = !guarded("setup", c.callbacks.setup, name);
  c.openIfNeeded();
  if (!failed) {
    c.endFrame();
    surface.present(*c.renderer);  // the renderer draws; the platform side shows it
  }
  virtualMs += 1000.0 / c.targetFps;  // the setup() frame takes one period too

  std::vector<double> frameMs;
  std::vector<double> stageMs[4];  // api, vertex, raster, resolve (--stats)
  double startupMs = -1;
  bool saveFailed = false;
  size_t nextEvent = 0;
  std::vector<InputEvent> queue;
  std::vector<std::string> saves;
  FrameCounters lastCounters;
  auto saveTo = [&](const std::string& pattern) {
    std::string err;
    if (!c.save(pattern, err)) {
      notice(name + ": " + err);
      saveFailed = true;
    }
  };

  for (long tick = 1; !failed; tick++) {
    Clock::time_point frameStart = Clock::now();
    queue.clear();
    Platform* platform = surface.platform();
    if (platform) platform->poll(queue);
    const size_t fromWindow = queue.size();
    saves.clear();
    while (nextEvent < events.size() && events[nextEvent].frame <= tick) {
      const InputEvent& e = events[nextEvent++].event;
      if (e.type == EventType::Save) saves.push_back(e.path);
      else queue.push_back(e);
    }
    for (size_t i = 0; i < queue.size(); i++) {
      InputEvent& e = queue[i];
      // A scripted press has no position: it happens where the mouse is.
      if (i >= fromWindow && e.type == EventType::MousePress) e.x = ::mouseX, e.y = ::mouseY;
      if (recorder.isOpen()) recorder.write(tick, e);
      deliver(e);
      if (c.exitRequested) break;
    }
    if (c.exitRequested || (platform && platform->closeRequested())) break;

    // Processing always runs the first draw(), even after noLoop() in setup().
    bool drawNow = c.looping || c.redrawRequested || frameCount == 0;
    c.redrawRequested = false;
    if (drawNow) {
      frameCount++;
      Clock::time_point t0 = Clock::now();
      const long long startNs = frameLog ? wallNs() : 0;
      beforeDraw();
      c.beginFrame();
      failed = !guarded("draw", c.callbacks.draw, name);
      if (failed) break;
      lastCounters = c.renderer->counters;
      c.endFrame();
      surface.present(*c.renderer);
      afterDraw();
      if (frameLog) {
        std::fprintf(frameLog, "frame=%d mouseX=%d mouseY=%d start_ns=%lld end_ns=%lld\n", frameCount, ::mouseX,
                     ::mouseY, startNs, wallNs());
        std::fflush(frameLog);  // read while the sketch runs
      }
      if (opt.stats) {  // 40 bytes a frame: only when asked for
        const double ms = msSince(t0);
        const FrameCounters& k = c.renderer->counters;
        frameMs.push_back(ms);
        stageMs[0].push_back(ms - k.vertexMs - k.rasterMs - k.resolveMs);
        stageMs[1].push_back(k.vertexMs), stageMs[2].push_back(k.rasterMs), stageMs[3].push_back(k.resolveMs);
      }
      if (startupMs < 0) startupMs = msSince(gProcessStart);
      for (const std::string& p : saves) saveTo(p);
      if (outEveryFrame) saveTo(out);
    }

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

  if (!failed && !out.empty() && !outEveryFrame) {
    saveTo(out);
    if (!saveFailed) notice(name + ": wrote " + out);
  }
  if (opt.stats)
    std::printf("stats: frames=%zu startup_ms=%.1f median_ms=%.2f p90_ms=%.2f\n", frameMs.size(),
                startupMs < 0 ? 0.0 : startupMs, percentile(frameMs, 0.5), percentile(frameMs, 0.9));
  if (opt.stats)
    std::printf("stages: api_ms=%.3f vertex_ms=%.3f raster_ms=%.3f resolve_ms=%.3f\n", percentile(stageMs[0], 0.5),
                percentile(stageMs[1], 0.5), percentile(stageMs[2], 0.5), percentile(stageMs[3], 0.5));
  // Which renderer ran (cpu or gl), on which backend, and the renderer's own words.
  if (opt.counters && c.renderer)
    std::printf("counters: triangles=%ld draw_calls=%ld renderer=%s backend=\"%s\" device=\"%s\"\n",
                lastCounters.triangles, lastCounters.drawCalls, surface.rendererKind().c_str(),
                surface.backendName().c_str(), c.renderer->description().c_str());
  std::fflush(stdout);
  recorder.close();
  if (frameLog) std::fclose(frameLog);
  c.renderer.reset();  // (before the surface: its GL objects need the context)
  return (failed || saveFailed) ? 1 : 0;
}
