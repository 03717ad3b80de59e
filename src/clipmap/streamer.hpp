#pragma once
// Asynchronous streaming of the clipmap's level data (Losasso & Hoppe 2004, sec. 4;
// docs/design.md, "streaming never stalls a frame"). One streamer serves every layer of a level
// set (level_set.hpp: the land's and the water's), with one pool of I/O threads and one byte
// budget. The I/O threads, each with its own LevelStore per layer and so its own GDAL handles,
// keep a CPU cache per layer and level: the level's n x n window plus a guard of g cells on every
// side (n + 2g a side, wrapped toroidally), recentred, coarse levels first (of any layer), when
// the level's target comes within g/2 of the cache's edge. The render thread's update() never
// reads the package: for each level from the coarsest down (the layers' levels in the order of
// their cells' size) it copies the texels its texture lacks for the level's target (toroidal
// strips) out of the cache, within one byte budget per update for all the layers. A level whose
// cache does not yet hold its target is not current, and neither are that layer's finer ones
// this update; once the budget binds, no finer level of any layer is: update() reports, per
// layer, the finest level from which every level is current, and the renderer draws from there
// (the coarser level fills the square, as when a high viewer drops levels) — detail goes, never
// a hole, never a wait. Each layer's coarsest pending level always moves, whatever the budget;
// when it has nothing to draw at its target (the first frame, a teleport), the render thread
// reads it itself (counted as a blocking fill), since there is no coarser level to fall back on.
// Batch rendering does not stream (every frame complete and deterministic: LevelStore::update);
// `littoral fly` does. The I/O threads' stores take each render store's layer, level offset and
// sea-beyond-data setting. A read that fails (a server gone, a file answering 404 or 500, a
// damaged tile) never stops the flight: the level stays at its last texels and is not current
// (its coarser level fills its square), the thread reopens the package's files and the level is
// retried after a delay that doubles from 0.25 s to 4 s, and the warning and the recovery are
// logged once per outage (it ends when no read has failed for 5 s after every level read again:
// GDAL's caches answer some reads while the server is still away). A layer's coarsest level
// that cannot be read keeps drawing its last texels (at its far edge a strip may be stale)
// unless it never had any: then the error stands.
// Plain C++ (threads), no GL.

#include "clipmap/level_store.hpp"

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace littoral::clipmap {

struct StreamOptions {
  int io_threads = 2;
  std::size_t budget_bytes = std::size_t{2} << 20;  // texture bytes uploaded per update()
  int guard_cells = 16;                             // the cache's margin, in the level's cells
  double read_delay_ms = 0.0;  // added to every strip read: tests, or to mimic a remote package
};

// CPU bytes of one land level's streaming cache: (n + 2g)^2 vertices' texels, normals and
// classes (a water level's holds texels only).
inline std::size_t stream_cache_bytes(int n, int guard_cells, bool classes) {
  return level_texture_bytes(n + 2 * guard_cells, classes);
}

struct StreamCounters {
  std::uint64_t strips_requested = 0;  // cache strips the I/O threads set out to read
  std::uint64_t strips_served = 0;     // ... and stored
  std::uint64_t bytes_read = 0;        // from the package, by the I/O threads
  std::uint64_t bytes_uploaded = 0;    // texture bytes handed to the renderer
  std::uint64_t texels_uploaded = 0;
  std::uint64_t blocking_fills = 0;    // coarsest level read on the render thread
  std::uint64_t levels_deferred = 0;   // level updates put off by the byte budget
  std::uint64_t levels_waiting = 0;    // level updates whose cache did not hold the target yet
  std::uint64_t read_failures = 0;     // level refreshes (I/O threads or blocking) that failed
  std::uint64_t outages = 0;           // times reads began to fail after succeeding
  std::string last_error;              // the last failure's message
  int queue_depth = 0;                 // levels whose cache was behind at the last update()
  // From a level being found waiting to its cache holding the target.
  std::uint64_t latency_count = 0;
  double latency_ms_sum = 0.0;
  double latency_ms_max = 0.0;
  double latency_ms_mean() const {
    return latency_count ? latency_ms_sum / static_cast<double>(latency_count) : 0.0;
  }
};

// Two streamers' counters as one (sums; the worst latency; the later error if `b` has one).
StreamCounters combined(const StreamCounters& a, const StreamCounters& b);

struct StreamUpdate {
  std::vector<TexelUpload> uploads;
  int first_current = 0;    // every level from here on is current at its target
  std::size_t bytes = 0;    // texture bytes in `uploads`
};

// One layer a streamer serves: the renderer's own store of it (its cell geometry, the delta
// bounds the streamer grows, the blocking fill's reader; not owned) over `layout`, whose level 0
// is level `offset` of the level set (the order in which the layers' levels are served: larger
// cells first).
struct StreamLayer {
  LevelStore* store = nullptr;
  ClipmapLayout layout{7, 1};
  int offset = 0;
};

class LevelStreamer {
 public:
  LevelStreamer(const package::TerrainPackage& package, const geo::SceneFrame& frame,
                std::vector<StreamLayer> layers, StreamOptions options);
  // One layer: `render_store` over `layout`.
  LevelStreamer(const package::TerrainPackage& package, const geo::SceneFrame& frame,
                const ClipmapLayout& layout, LevelStore& render_store, StreamOptions options);
  ~LevelStreamer();
  LevelStreamer(const LevelStreamer&) = delete;
  LevelStreamer& operator=(const LevelStreamer&) = delete;

  // The viewer's map-frame position; each layer's levels finer than its `first` are neither
  // requested nor updated. One update per layer, in the layers' order.
  std::vector<StreamUpdate> update(double x_m, double y_m, const std::vector<int>& first);
  // The one layer's (a streamer of one layer).
  StreamUpdate update(double x_m, double y_m, int first);

  // The cached texel of vertex (X, Y) of a layer's level, if its cache holds it (no I/O).
  std::optional<Texel> cached_texel(int level, std::int64_t x, std::int64_t y, int layer = 0) const;

  StreamCounters counters() const;
  // Blocks until every requested cache holds its target's window with room to spare (tests and
  // benchmarks only; the renderer never calls it). False if that took longer than `timeout`.
  bool wait_idle(std::chrono::milliseconds timeout) const;
  // CPU memory of one level's cache (the first layer's) and of all the layers' (fixed by n, g
  // and the level counts).
  std::size_t cache_bytes_per_level() const;
  std::size_t cache_bytes() const;
  const StreamOptions& options() const { return options_; }

 private:
  struct Cache;
  struct Layer;
  struct Job {
    int layer = -1;
    int level = -1;
  };
  using Clock = std::chrono::steady_clock;
  bool holds(const Cache& cache, Int2 target, int slack) const;
  bool needs_refresh(const Cache& cache) const;
  // The layers' levels from the largest cells down (ties: the layers' order).
  std::vector<Job> coarse_first() const;
  Job next_job() const;  // the coarsest cache that needs refreshing and is not busy
  void io_loop(int thread);
  void copy_out(const Layer& layer, int level, const std::vector<SampleRect>& strips, StreamUpdate& out);
  void fill_blocking(const Layer& layer, int level, Int2 target, StreamUpdate& out);
  // Under the lock: a refresh of `cache` failed / succeeded.
  void record_failure(Cache& cache, const std::string& error);
  void record_success(Cache& cache);
  // Logs the end of an outage once no read has failed for a while after it (the lock held), or
  // at once when `last` (the streamer stops).
  void settle_outage(bool last = false);

  StreamOptions options_;
  int n_;
  int cache_n_;       // n + 2g
  std::vector<std::unique_ptr<Layer>> layers_;
  std::vector<Job> order_;  // coarse_first(), once
  mutable std::mutex mutex_;
  mutable std::condition_variable work_;   // the I/O threads wait here for targets
  mutable std::condition_variable served_; // wait_idle() waits here
  bool stop_ = false;
  StreamCounters counters_;
  std::optional<Clock::time_point> failing_since_;  // reads fail since then
  std::optional<Clock::time_point> recovered_at_;   // every level read again then (settle_outage)
  std::vector<std::thread> threads_;
};

// One update of a layer's level data for a viewer at map (x, y), levels from `first` on: from
// the streamer when there is one (null: synchronously from the store, toroidally unless told
// otherwise, every level from `first` current). `bytes` counts the texture bytes either way.
StreamUpdate update_level_data(LevelStore& store, LevelStreamer* streamer, double x_m, double y_m,
                               int first, bool toroidal = true);

}  // namespace littoral::clipmap
