#include "clipmap/streamer.hpp"

#include "core/check.hpp"
#include "core/log.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace littoral::clipmap {

StreamCounters combined(const StreamCounters& a, const StreamCounters& b) {
  StreamCounters c = a;
  c.strips_requested += b.strips_requested;
  c.strips_served += b.strips_served;
  c.bytes_read += b.bytes_read;
  c.bytes_uploaded += b.bytes_uploaded;
  c.texels_uploaded += b.texels_uploaded;
  c.blocking_fills += b.blocking_fills;
  c.levels_deferred += b.levels_deferred;
  c.levels_waiting += b.levels_waiting;
  c.read_failures += b.read_failures;
  c.outages += b.outages;
  if (!b.last_error.empty()) c.last_error = b.last_error;
  c.queue_depth += b.queue_depth;
  c.latency_count += b.latency_count;
  c.latency_ms_sum += b.latency_ms_sum;
  c.latency_ms_max = std::max(c.latency_ms_max, b.latency_ms_max);
  return c;
}

// One level's CPU cache: the samples of the window [origin, origin + size) on each axis, stored
// toroidally. Guarded by the streamer's mutex, except that an I/O thread reads the package for
// a busy cache without holding it.
struct LevelStreamer::Cache {
  Cache(int size, bool with_classes, bool with_normals)
      : texels(size), classes(with_classes ? size : 1), normals(with_normals ? size : 1) {}
  ToroidalBuffer<Texel> texels;
  ToroidalBuffer<std::uint8_t> classes;
  ToroidalBuffer<NormalQuad> normals;
  bool valid = false;
  Int2 origin;
  std::optional<Int2> target;  // the level's n x n window's origin, last posted
  bool busy = false;           // an I/O thread is refreshing it
  std::optional<Clock::time_point> waiting_since;
  int failures = 0;                         // refreshes failed in a row
  std::optional<Clock::time_point> retry_at;  // not retried before then
};

// One layer: its render store and layout, a cache per level, what its textures hold, and an
// I/O thread's reader of it per thread.
struct LevelStreamer::Layer {
  StreamLayer spec;
  std::size_t texel_bytes = 0;
  std::vector<std::unique_ptr<Cache>> caches;
  std::vector<Int2> gpu_origin;
  std::vector<bool> gpu_valid;
  std::vector<std::unique_ptr<LevelStore>> readers;  // one per I/O thread
};

LevelStreamer::LevelStreamer(const package::TerrainPackage& package, const geo::SceneFrame& frame,
                             const ClipmapLayout& layout, LevelStore& render_store,
                             StreamOptions options)
    : LevelStreamer(package, frame, std::vector<StreamLayer>{{&render_store, layout, 0}}, options) {}

LevelStreamer::LevelStreamer(const package::TerrainPackage& package, const geo::SceneFrame& frame,
                             std::vector<StreamLayer> layers, StreamOptions options)
    : options_(options), n_(layers.at(0).layout.n()), cache_n_(n_ + 2 * options.guard_cells) {
  LITTORAL_CHECK(options.io_threads >= 1 && options.io_threads <= 16, "1 to 16 I/O threads");
  LITTORAL_CHECK(options.guard_cells >= 2 && options.guard_cells <= n_, "a guard of 2 to n cells");
  LITTORAL_CHECK(options.budget_bytes > 0, "a positive upload budget");
  for (const StreamLayer& spec : layers) {
    LITTORAL_CHECK(spec.store != nullptr && spec.layout.n() == n_, "layers of one n");
    auto layer = std::make_unique<Layer>();
    layer->spec = spec;
    const LevelStore& store = *spec.store;
    layer->texel_bytes = store.has_normals() ? land_vertex_bytes(store.has_classes()) : sizeof(Texel);
    const auto count = static_cast<std::size_t>(spec.layout.level_count());
    for (std::size_t l = 0; l < count; ++l) {
      layer->caches.push_back(std::make_unique<Cache>(cache_n_, store.has_classes(), store.has_normals()));
    }
    layer->gpu_origin.resize(count);
    layer->gpu_valid.assign(count, false);
    for (int t = 0; t < options.io_threads; ++t) {  // readers of the render store's layer
      layer->readers.push_back(std::make_unique<LevelStore>(package, frame, spec.layout, store.layer(),
                                                            store.level_offset()));
      layer->readers.back()->set_sea_beyond_data(store.sea_beyond_data());
    }
    layers_.push_back(std::move(layer));
  }
  order_ = coarse_first();
  for (int t = 0; t < options.io_threads; ++t) threads_.emplace_back([this, t] { io_loop(t); });
}

LevelStreamer::~LevelStreamer() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  work_.notify_all();
  for (std::thread& thread : threads_) thread.join();
  settle_outage(true);  // the flight ends: an outage that had ended is told so
}

std::vector<LevelStreamer::Job> LevelStreamer::coarse_first() const {
  std::vector<Job> jobs;
  int top = 0;
  for (const auto& layer : layers_) top = std::max(top, layer->spec.offset + layer->spec.layout.level_count() - 1);
  for (int u = top; u >= 0; --u) {
    for (int k = 0; k < static_cast<int>(layers_.size()); ++k) {
      const Layer& layer = *layers_[static_cast<std::size_t>(k)];
      const int level = u - layer.spec.offset;
      if (level >= 0 && level < layer.spec.layout.level_count()) jobs.push_back({k, level});
    }
  }
  return jobs;
}

// Whether the cache's window holds the n x n window at `target` with `slack` cells to spare.
bool LevelStreamer::holds(const Cache& cache, Int2 target, int slack) const {
  const int n = n_;
  return cache.valid && cache.origin.x + slack <= target.x &&
         target.x + n + slack <= cache.origin.x + cache_n_ && cache.origin.y + slack <= target.y &&
         target.y + n + slack <= cache.origin.y + cache_n_;
}

bool LevelStreamer::needs_refresh(const Cache& cache) const {
  return cache.target && !holds(cache, *cache.target, options_.guard_cells / 2);
}

LevelStreamer::Job LevelStreamer::next_job() const {
  const Clock::time_point now = Clock::now();
  for (const Job& job : order_) {
    const Cache& cache = *layers_[static_cast<std::size_t>(job.layer)]->caches[static_cast<std::size_t>(job.level)];
    if (!cache.busy && needs_refresh(cache) && (!cache.retry_at || *cache.retry_at <= now)) return job;
  }
  return {};
}

void LevelStreamer::record_failure(Cache& cache, const std::string& error) {
  ++counters_.read_failures;
  counters_.last_error = error;
  ++cache.failures;
  const double delay_s = std::min(4.0, 0.25 * std::ldexp(1.0, std::min(cache.failures, 8) - 1));
  cache.retry_at = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(delay_s));
  recovered_at_.reset();  // a read that succeeded meanwhile did not end the outage
  if (!failing_since_) {
    failing_since_ = Clock::now();
    ++counters_.outages;
    log::warn("streaming: the terrain package cannot be read ({}); the levels it cannot read "
              "are drawn coarser and retried", error);
  }
}

void LevelStreamer::record_success(Cache& cache) {
  cache.failures = 0;
  cache.retry_at.reset();
  const bool any_failing = std::any_of(layers_.begin(), layers_.end(), [](const auto& layer) {
    return std::any_of(layer->caches.begin(), layer->caches.end(),
                       [](const auto& c) { return c->failures > 0; });
  });
  if (failing_since_ && !any_failing && !recovered_at_) recovered_at_ = Clock::now();
  settle_outage();
}

void LevelStreamer::settle_outage(bool last) {
  // Reads can succeed from GDAL's caches while the server is still away: an outage ends when
  // every level reads again and none fails for kOutageSettle after that.
  constexpr auto kOutageSettle = std::chrono::seconds(5);  // longer than the longest retry delay
  if (!failing_since_ || !recovered_at_ || (!last && Clock::now() - *recovered_at_ < kOutageSettle)) return;
  const double s = std::chrono::duration<double>(*recovered_at_ - *failing_since_).count();
  log::info("streaming: the terrain package reads again after {:.1f} s ({} level reads failed so far)",
            s, counters_.read_failures);
  failing_since_.reset();
  recovered_at_.reset();
}

void LevelStreamer::io_loop(int thread) {
  std::unique_lock lock(mutex_);
  for (;;) {
    // Timed, so that a level put off after a failure is retried when its delay is over.
    while (!stop_ && next_job().layer < 0) {
      work_.wait_for(lock, std::chrono::milliseconds(100));
      settle_outage();
    }
    if (stop_) return;
    const Job job = next_job();
    const int level = job.level;
    LevelStore& reader = *layers_[static_cast<std::size_t>(job.layer)]->readers[static_cast<std::size_t>(thread)];
    Cache& cache = *layers_[static_cast<std::size_t>(job.layer)]->caches[static_cast<std::size_t>(level)];
    cache.busy = true;
    const Int2 to{cache.target->x - options_.guard_cells, cache.target->y - options_.guard_cells};
    const std::vector<SampleRect> strips =
        cache.valid ? exposed_samples(cache.origin, to, cache_n_)
                    : std::vector<SampleRect>{{to.x, to.y, cache_n_, cache_n_}};
    counters_.strips_requested += strips.size();
    lock.unlock();
    // The package is read without the lock: the render thread goes on copying other levels.
    std::vector<LevelStore::Samples> samples;
    const std::uint64_t before = reader.counters().bytes_read;
    std::optional<std::string> error;
    try {
      for (const SampleRect& strip : strips) {
        if (options_.read_delay_ms > 0.0) {
          std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(options_.read_delay_ms));
        }
        samples.push_back(reader.read_samples(level, strip));
      }
    } catch (const std::exception& e) {
      error = e.what();
      reader.reopen_package();
    }
    lock.lock();
    counters_.bytes_read += reader.counters().bytes_read - before;
    if (error) {  // the cache keeps what it held; the level is retried later
      cache.busy = false;
      record_failure(cache, *error);
      served_.notify_all();
      continue;
    }
    record_success(cache);
    for (std::size_t k = 0; k < strips.size(); ++k) {
      const SampleRect& strip = strips[k];
      for (int j = 0; j < strip.height; ++j) {
        for (int i = 0; i < strip.width; ++i) {
          const auto at = static_cast<std::size_t>(j) * static_cast<std::size_t>(strip.width) +
                          static_cast<std::size_t>(i);
          cache.texels.at(strip.x + i, strip.y + j) = samples[k].texels[at];
          if (!samples[k].normals.empty()) cache.normals.at(strip.x + i, strip.y + j) = samples[k].normals[at];
          if (!samples[k].classes.empty()) cache.classes.at(strip.x + i, strip.y + j) = samples[k].classes[at];
        }
      }
      ++counters_.strips_served;
    }
    cache.origin = to;
    cache.valid = true;
    cache.busy = false;
    if (cache.waiting_since && holds(cache, *cache.target, 0)) {
      const double ms = std::chrono::duration<double, std::milli>(Clock::now() - *cache.waiting_since).count();
      ++counters_.latency_count;
      counters_.latency_ms_sum += ms;
      counters_.latency_ms_max = std::max(counters_.latency_ms_max, ms);
      cache.waiting_since.reset();
    }
    served_.notify_all();
  }
}

// Texture uploads of `strips` of a level (level coordinates, inside its current target) from
// its cache.
void LevelStreamer::copy_out(const Layer& layer, int level, const std::vector<SampleRect>& strips,
                             StreamUpdate& out) {
  const Cache& cache = *layer.caches[static_cast<std::size_t>(level)];
  LevelStore& store = *layer.spec.store;
  const bool classes = store.has_classes(), normals = store.has_normals();
  for (const SampleRect& strip : strips) {
    for (const TexelRect& rect : wrapped_texels(strip, n_)) {
      TexelUpload upload{level, rect, {}, {}, {}};
      const std::size_t count = static_cast<std::size_t>(rect.width) * rect.height;
      upload.texels.reserve(count);
      if (normals) upload.normals.reserve(count);
      if (classes) upload.classes.reserve(count);
      for (int j = 0; j < rect.height; ++j) {
        for (int i = 0; i < rect.width; ++i) {
          const Texel& t = cache.texels.at(rect.sample_x + i, rect.sample_y + j);
          store.extend_bounds(level, t);
          upload.texels.push_back(t);
          if (normals) upload.normals.push_back(cache.normals.at(rect.sample_x + i, rect.sample_y + j));
          if (classes) upload.classes.push_back(cache.classes.at(rect.sample_x + i, rect.sample_y + j));
        }
      }
      out.bytes += count * layer.texel_bytes;
      counters_.texels_uploaded += count;
      out.uploads.push_back(std::move(upload));
    }
  }
}

// The coarsest level read whole at its target on the render thread (the lock is not held).
void LevelStreamer::fill_blocking(const Layer& layer, int level, Int2 target, StreamUpdate& out) {
  const int n = n_;
  const SampleRect whole{target.x, target.y, n, n};
  LevelStore& store = *layer.spec.store;
  const LevelStore::Samples samples = store.read_samples(level, whole);
  for (const TexelRect& rect : wrapped_texels(whole, n)) {
    TexelUpload upload{level, rect, {}, {}, {}};
    for (int j = 0; j < rect.height; ++j) {
      for (int i = 0; i < rect.width; ++i) {
        const auto at = static_cast<std::size_t>(rect.sample_y - target.y + j) * static_cast<std::size_t>(n) +
                        static_cast<std::size_t>(rect.sample_x - target.x + i);
        store.extend_bounds(level, samples.texels[at]);
        upload.texels.push_back(samples.texels[at]);
        if (!samples.normals.empty()) upload.normals.push_back(samples.normals[at]);
        if (!samples.classes.empty()) upload.classes.push_back(samples.classes[at]);
      }
    }
    out.bytes += upload.texels.size() * layer.texel_bytes;
    out.uploads.push_back(std::move(upload));
  }
}

StreamUpdate LevelStreamer::update(double x_m, double y_m, int first) {
  LITTORAL_CHECK(layers_.size() == 1, "one layer");
  return update(x_m, y_m, std::vector<int>{first}).front();
}

std::vector<StreamUpdate> LevelStreamer::update(double x_m, double y_m, const std::vector<int>& first) {
  LITTORAL_CHECK(first.size() == layers_.size(), "a first level per layer");
  std::vector<std::vector<Int2>> targets;
  std::vector<StreamUpdate> out(layers_.size());
  for (std::size_t k = 0; k < layers_.size(); ++k) {
    const Layer& layer = *layers_[k];
    LITTORAL_CHECK(first[k] >= 0 && first[k] < layer.spec.layout.level_count(), "first level within the layout");
    targets.push_back(layer.spec.layout.origins_around(layer.spec.store->viewer_cells(x_m),
                                                       layer.spec.store->viewer_cells(y_m)));
    out[k].first_current = first[k];
  }
  std::unique_lock lock(mutex_);
  for (std::size_t k = 0; k < layers_.size(); ++k) {
    Layer& layer = *layers_[k];
    for (int l = first[k]; l < layer.spec.layout.level_count(); ++l) {
      layer.caches[static_cast<std::size_t>(l)]->target = targets[k][static_cast<std::size_t>(l)];
    }
  }
  work_.notify_all();
  std::vector<bool> stopped(layers_.size(), false);
  std::vector<bool> moved(layers_.size(), false);  // the layer's coarsest pending level has
  std::size_t bytes_total = 0;
  bool budget_bound = false;
  for (const Job& job : order_) {
    const auto k = static_cast<std::size_t>(job.layer);
    Layer& layer = *layers_[k];
    const int l = job.level;
    if (stopped[k] || l < first[k]) continue;
    const auto index = static_cast<std::size_t>(l);
    const Int2 target = targets[k][index];
    if (layer.gpu_valid[index] && layer.gpu_origin[index] == target) continue;
    // Once the budget binds, no finer level of any layer moves; a layer's coarsest pending
    // level moves whatever the budget.
    if (budget_bound && moved[k]) {
      out[k].first_current = l + 1;
      stopped[k] = true;
      continue;
    }
    Cache& cache = *layer.caches[index];
    const bool coarsest = l == layer.spec.layout.level_count() - 1;
    if (!holds(cache, target, 0) && coarsest) {
      // After a failure the coarsest level keeps its last texels until its retry is due.
      if (layer.gpu_valid[index] && cache.retry_at && *cache.retry_at > Clock::now()) continue;
      lock.unlock();
      const std::size_t before = out[k].bytes;
      std::optional<std::string> error;
      try {
        fill_blocking(layer, l, target, out[k]);
      } catch (const std::exception& e) {
        if (!layer.gpu_valid[index]) throw;  // nothing drawn yet and nothing coarser to draw
        error = e.what();
        layer.spec.store->reopen_package();
      }
      bytes_total += out[k].bytes - before;
      lock.lock();
      if (error) {
        record_failure(cache, *error);
        continue;
      }
      record_success(cache);
      ++counters_.blocking_fills;
      counters_.texels_uploaded += static_cast<std::uint64_t>(n_) * n_;
    } else if (!holds(cache, target, 0)) {
      ++counters_.levels_waiting;
      if (!cache.waiting_since) cache.waiting_since = Clock::now();
      out[k].first_current = l + 1;
      stopped[k] = true;
      continue;
    } else {
      const std::vector<SampleRect> strips =
          layer.gpu_valid[index] ? exposed_samples(layer.gpu_origin[index], target, n_)
                                 : std::vector<SampleRect>{{target.x, target.y, n_, n_}};
      std::size_t bytes = 0;
      for (const SampleRect& r : strips) bytes += static_cast<std::size_t>(r.area()) * layer.texel_bytes;
      // Something moves every update, however small the budget: each layer's coarsest pending level.
      if (moved[k] && bytes_total > 0 && bytes_total + bytes > options_.budget_bytes) {
        ++counters_.levels_deferred;
        budget_bound = true;
        out[k].first_current = l + 1;
        stopped[k] = true;
        continue;
      }
      const std::size_t before = out[k].bytes;
      copy_out(layer, l, strips, out[k]);
      bytes_total += out[k].bytes - before;
    }
    moved[k] = true;
    layer.gpu_origin[index] = target;
    layer.gpu_valid[index] = true;
  }
  counters_.queue_depth = 0;
  for (std::size_t k = 0; k < layers_.size(); ++k) {
    counters_.bytes_uploaded += out[k].bytes;
    for (const auto& cache : layers_[k]->caches) counters_.queue_depth += cache->busy || needs_refresh(*cache);
  }
  return out;
}

std::optional<Texel> LevelStreamer::cached_texel(int level, std::int64_t x, std::int64_t y, int layer) const {
  const std::lock_guard lock(mutex_);
  const Cache& cache = *layers_.at(static_cast<std::size_t>(layer))->caches.at(static_cast<std::size_t>(level));
  if (!cache.valid || x < cache.origin.x || y < cache.origin.y || x >= cache.origin.x + cache_n_ ||
      y >= cache.origin.y + cache_n_) {
    return std::nullopt;
  }
  return cache.texels.at(x, y);
}

StreamCounters LevelStreamer::counters() const {
  const std::lock_guard lock(mutex_);
  return counters_;
}

bool LevelStreamer::wait_idle(std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return served_.wait_for(lock, timeout, [&] {
    return std::none_of(layers_.begin(), layers_.end(), [&](const auto& layer) {
      return std::any_of(layer->caches.begin(), layer->caches.end(),
                         [&](const auto& cache) { return cache->busy || needs_refresh(*cache); });
    });
  });
}

std::size_t LevelStreamer::cache_bytes_per_level() const {
  return static_cast<std::size_t>(cache_n_) * static_cast<std::size_t>(cache_n_) * layers_.front()->texel_bytes;
}

std::size_t LevelStreamer::cache_bytes() const {
  std::size_t bytes = 0;
  for (const auto& layer : layers_) {
    bytes += static_cast<std::size_t>(cache_n_) * static_cast<std::size_t>(cache_n_) * layer->texel_bytes *
             layer->caches.size();
  }
  return bytes;
}

StreamUpdate update_level_data(LevelStore& store, LevelStreamer* streamer, double x_m, double y_m,
                               int first, bool toroidal) {
  if (streamer) return streamer->update(x_m, y_m, first);
  StreamUpdate out;
  out.first_current = first;
  out.uploads = store.update(x_m, y_m, toroidal, first);
  const std::size_t vertex_bytes = store.has_normals() ? land_vertex_bytes(store.has_classes()) : sizeof(Texel);
  for (const TexelUpload& upload : out.uploads) out.bytes += upload.texels.size() * vertex_bytes;
  return out;
}

}  // namespace littoral::clipmap
