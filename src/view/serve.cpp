// `serve`: the page, the walk (thesis 3.1) for the p and v the user drags out, and one tiling
// job at a time (thesis 3.2-3.4) in a thread of its own, cancelled from its progress callback
// (docs/serve_api.md).
#include "view/serve.h"

#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"
#include "mesh/mesh.h"
#include "output/sheets/workshop.h"
#include "output/tiling_document.h"
#include "tiling/tiling.h"
#include "view/tar_archive.h"
#include "view/view_page.h"
#include "walk/walk.h"
#include "windows/windows.h"

#include <httplib.h>
#include <sys/socket.h>

#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace straightstrip::view {
namespace {

// Request bodies are a few numbers; anything larger is refused unread.
constexpr std::size_t kMaxBody = 64 * 1024;
// A clicked point lies on the mesh up to the page's single precision (about 1e-7 of the
// mesh's size); a point farther than this fraction of the bounding-box diagonal was not
// clicked on the mesh.
constexpr double kOnMeshFraction = 1e-4;

// A request the client got wrong: answered with `status` and the message.
struct BadRequest : std::runtime_error {
  BadRequest(int code, const std::string& message) : std::runtime_error(message), status(code) {}
  int status;
};
// Thrown from the tiling's progress callback when the job was cancelled.
struct Cancelled {};

void answer(httplib::Response& res, int status, const nlohmann::json& body) {
  res.status = status;
  res.set_content(body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), "application/json");
}
void answer_error(httplib::Response& res, int status, const std::string& message) {
  answer(res, status, {{"error", message}});
}

nlohmann::json parse_body(const httplib::Request& req) {
  // httplib refuses a longer Content-Length unread; a chunked body is measured once read.
  if (req.body.size() > kMaxBody) throw BadRequest(413, "request body over " + std::to_string(kMaxBody) + " bytes");
  try {
    nlohmann::json body = nlohmann::json::parse(req.body);
    if (!body.is_object()) throw BadRequest(400, "the request body must be a JSON object");
    return body;
  } catch (const nlohmann::json::parse_error& e) {
    throw BadRequest(400, std::string("malformed JSON: ") + e.what());
  }
}

std::string shortest(double d) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, d);
  return std::string(buffer, end);
}

// A JSON number is read as the shortest decimal that gives it back (what JavaScript's String
// writes), a string exactly as the command line reads its options.
InputNumber input_number(const nlohmann::json& j, const std::string& what) {
  std::string text;
  if (j.is_string()) {
    text = j.get<std::string>();
  } else if (j.is_number()) {
    text = shortest(j.get<double>());
  } else {
    throw BadRequest(400, what + " must be a number");
  }
  const auto value = parse_decimal(text);
  if (!value) throw BadRequest(400, what + " '" + text + "' is not a finite decimal number");
  return *value;
}

std::array<InputNumber, 3> input_triple(const nlohmann::json& body, const std::string& key) {
  if (!body.contains(key) || !body[key].is_array() || body[key].size() != 3)
    throw BadRequest(400, "\"" + key + "\" must be an array of three numbers [x, y, z]");
  return {input_number(body[key][0], key + "[0]"), input_number(body[key][1], key + "[1]"),
          input_number(body[key][2], key + "[2]")};
}

std::string kernel_of(const nlohmann::json& body) {
  const std::string kernel = body.contains("kernel") ? (body["kernel"].is_string() ? body["kernel"].get<std::string>() : "?")
                                                     : "double";
  if (kernel != "double" && kernel != "exact") throw BadRequest(400, "\"kernel\" must be \"double\" or \"exact\"");
  return kernel;
}

double bounding_diagonal(const PageMesh& mesh) {
  std::array<double, 3> lo = mesh.positions.at(0), hi = lo;
  for (const auto& p : mesh.positions)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  return std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
}

// One tiling run: its progress as the tiling reports it, then its document or its failure.
struct Job {
  int id = 0;
  std::atomic<bool> cancel{false};
  std::mutex mutex;  // guards the fields below
  std::string state = "running";  // running, done, failed, cancelled
  int strips = 0, estimate = 0;
  nlohmann::json tiling;
  std::string obj, error;
  int failure_status = 0;  // as the command's exit status: 1 computation, 2 input
  std::string sheets;      // the workshop folder as a tar archive, made on the first download
};

class Server {
 public:
  explicit Server(const ServeOptions& options) : options_(options) {
    raw_ = read_mesh(options.mesh);
    ValidationOptions validation;
    validation.triangulate_polygons = options.triangulate;
    topology_ = build_disk_topology(raw_, validation);
    page_mesh_ = page_mesh(raw_, topology_);
    diagonal_ = bounding_diagonal(page_mesh_);
    page_ = view_page(page_mesh_, nullptr, true);
  }

  int run(std::ostream& out, std::ostream& err) {
    httplib::Server http;
    http.set_payload_max_length(kMaxBody);
    // httplib's default, SO_REUSEPORT, would let a second server share a port in use; reusing
    // only an address left in TIME_WAIT refuses that.
    http.set_socket_options([](socket_t sock) {
      int yes = 1;
      setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    });
    http.Get("/", [this](const httplib::Request&, httplib::Response& res) { res.set_content(page_, "text/html"); });
    http.Post("/api/walk", [this](const httplib::Request& req, httplib::Response& res) { guarded(res, [&] { walk(req, res); }); });
    http.Post("/api/tile", [this](const httplib::Request& req, httplib::Response& res) { guarded(res, [&] { start(req, res); }); });
    http.Get(R"(/api/jobs/(\d+))", [this](const httplib::Request& req, httplib::Response& res) { guarded(res, [&] { report(req, res); }); });
    http.Get(R"(/api/jobs/(\d+)/sheets)", [this](const httplib::Request& req, httplib::Response& res) { guarded(res, [&] { sheets(req, res); }); });
    http.Delete(R"(/api/jobs/(\d+))", [this](const httplib::Request& req, httplib::Response& res) { guarded(res, [&] { cancel(req, res); }); });
    // Every other path, and the 413 of an oversized body, gets its status with a message.
    http.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
      if (!res.body.empty()) return;
      if (res.status == 413) return answer_error(res, 413, "request body over " + std::to_string(kMaxBody) + " bytes");
      if (res.status == 404) return answer_error(res, 404, "no such path: " + req.path + " (docs/serve_api.md)");
      answer_error(res, res.status, "request refused (HTTP " + std::to_string(res.status) + ")");
    });
    const int port = options_.port == 0 ? http.bind_to_any_port("127.0.0.1") : (http.bind_to_port("127.0.0.1", options_.port) ? options_.port : -1);
    if (port < 0) {
      err << "straightstrip: error: cannot listen on 127.0.0.1:" << options_.port << "\n";
      return 2;
    }
    out << "straightstrip: serving " << options_.mesh << " (" << page_mesh_.faces.size() << " faces) at http://127.0.0.1:"
        << port << "/ ; stop with Ctrl-C" << std::endl;
    http.listen_after_bind();
    if (worker_.joinable()) worker_.join();
    return 0;
  }

 private:
  template <class F>
  void guarded(httplib::Response& res, F&& handle) {
    try {
      handle();
    } catch (const BadRequest& e) {
      answer_error(res, e.status, e.what());
    } catch (const InputError& e) {
      answer_error(res, 400, e.what());
    } catch (const WalkError& e) {
      answer_error(res, 422, e.what());
    } catch (const std::exception& e) {
      answer_error(res, 500, std::string("internal error: ") + e.what());
    }
  }

  // Each kernel's mesh, built on first use; the mesh caches what it computes, so one thread at
  // a time uses it (walks are short; a tiling job builds a mesh of its own).
  template <Kernel K>
  const Mesh<K>& shared_mesh() {
    auto& slot = std::get<std::unique_ptr<Mesh<K>>>(meshes_);
    if (!slot) slot = std::make_unique<Mesh<K>>(RawMesh(raw_), Topology(topology_));
    return *slot;
  }

  RunInput run_input(const nlohmann::json& body, DegeneracyLog& log) {
    RunInput input{options_.mesh, input_triple(body, "point"), input_triple(body, "direction")};
    std::lock_guard lock(walk_mutex_);
    const double distance = snap_to_mesh(shared_mesh<DoubleKernel>(), input.point, log).distance;
    if (distance > kOnMeshFraction * diagonal_)
      throw BadRequest(400, "the point (" + shortest(input.point[0].nearest) + ", " + shortest(input.point[1].nearest) +
                                ", " + shortest(input.point[2].nearest) + ") is " + shortest(distance) +
                                " from the mesh (more than " + shortest(kOnMeshFraction) +
                                " of its bounding-box diagonal): pick a point on it");
    return input;
  }

  template <Kernel K>
  nlohmann::json walk_with(const RunInput& input) {
    const auto t0 = std::chrono::steady_clock::now();
    DegeneracyLog log;
    std::lock_guard lock(walk_mutex_);
    const Mesh<K>& mesh = shared_mesh<K>();
    const SourceGeodesic<K> walk = trace_source_geodesic(mesh, input.point, input.direction, log);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return walk_document(mesh, input, walk, log, seconds);
  }

  void walk(const httplib::Request& req, httplib::Response& res) {
    const nlohmann::json body = parse_body(req);
    DegeneracyLog snap_log;
    const RunInput input = run_input(body, snap_log);
    if (kernel_of(body) == "exact") {
      std::unique_lock exact(exact_mutex_, std::try_to_lock);
      if (!exact.owns_lock()) throw BadRequest(409, "busy: an exact-kernel tiling is running (the exact kernel runs one "
                                                    "computation at a time); walk with the double kernel or wait");
      return answer(res, 200, walk_with<ExactKernel>(input));
    }
    answer(res, 200, walk_with<DoubleKernel>(input));
  }

  void start(const httplib::Request& req, httplib::Response& res) {
    const nlohmann::json body = parse_body(req);
    if (!body.contains("width")) throw BadRequest(400, "\"width\" is missing: the material width δ, a positive number");
    const InputNumber width = input_number(body["width"], "width");
    if (width.exact <= 0) throw BadRequest(400, "\"width\" must be positive (the material width δ)");
    const std::string kernel = kernel_of(body);
    DegeneracyLog snap_log;
    const RunInput input = run_input(body, snap_log);
    std::lock_guard lock(jobs_mutex_);
    if (running_ && running_->state_running())
      throw BadRequest(409, "busy: tiling job " + std::to_string(running_->job->id) +
                                " is running; one tiling runs at a time (cancel it with DELETE /api/jobs/" +
                                std::to_string(running_->job->id) + ")");
    if (worker_.joinable()) worker_.join();
    auto job = std::make_shared<Job>();
    job->id = ++last_job_;
    jobs_[job->id] = job;
    running_ = Running{job};
    worker_ = std::thread([this, job, input, width, kernel] {
      if (kernel == "exact") {
        std::lock_guard exact(exact_mutex_);
        run_job<ExactKernel>(*job, input, width);
      } else {
        run_job<DoubleKernel>(*job, input, width);
      }
    });
    answer(res, 202, {{"job", job->id}});
  }

  template <Kernel K>
  void run_job(Job& job, const RunInput& input, const InputNumber& width) {
    try {
      const auto t0 = std::chrono::steady_clock::now();
      const Mesh<K> mesh{RawMesh(raw_), Topology(topology_)};
      DegeneracyLog log;
      const SourceGeodesic<K> walk = trace_source_geodesic(mesh, input.point, input.direction, log);
      TilingOptions options;  // the defaults of `tile`
      options.progress = [&job](int done, int estimate) {
        {
          std::lock_guard lock(job.mutex);
          job.strips = done;
          job.estimate = estimate;
        }
        if (job.cancel) throw Cancelled{};
      };
      const Tiling<K> tiling = tile(mesh, walk, K::from_input(width), log, options);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      nlohmann::json doc = tiling_document(mesh, input, width, options.severing, walk, tiling);
      add_tiling_stats<K>(doc, tiling, log, seconds, {0, 0, 0});
      const NamedPolylines lines = tiling_polylines(tiling);
      std::string obj = polylines_obj(lines.lines, lines.names);
      std::lock_guard lock(job.mutex);
      job.tiling = std::move(doc);
      job.obj = std::move(obj);
      job.state = "done";
    } catch (const Cancelled&) {
      finish(job, "cancelled", "", 0);
    } catch (const InputError& e) {
      finish(job, "failed", e.what(), 2);
    } catch (const std::bad_alloc&) {
      finish(job, "failed", "out of memory", 1);
    } catch (const std::exception& e) {  // TilingError, WalkError, UnsupportedVertex, UndecidableSign
      finish(job, "failed", e.what(), 1);
    }
  }
  static void finish(Job& job, const std::string& state, const std::string& error, int status) {
    std::lock_guard lock(job.mutex);
    job.state = state;
    job.error = error;
    job.failure_status = status;
  }

  std::shared_ptr<Job> job_of(const httplib::Request& req) {
    std::lock_guard lock(jobs_mutex_);
    const auto it = jobs_.find(std::stoi(req.matches[1]));
    if (it == jobs_.end()) throw BadRequest(404, "no tiling job " + std::string(req.matches[1]));
    return it->second;
  }

  void report(const httplib::Request& req, httplib::Response& res) {
    const std::shared_ptr<Job> job = job_of(req);
    std::lock_guard lock(job->mutex);
    nlohmann::json body = {{"job", job->id}, {"state", job->state}, {"strips", job->strips}, {"estimate", job->estimate}};
    if (job->state == "done") {
      body["tiling"] = job->tiling;
      body["obj"] = job->obj;
    }
    if (job->state == "failed") {
      body["error"] = job->error;
      body["status"] = job->failure_status;
    }
    answer(res, 200, body);
  }

  // The folder `straightstrip sheets MESH TILING -o sheets` writes for the job's tiling, with
  // the command's default options, as one tar archive (docs/serve_api.md).
  void sheets(const httplib::Request& req, httplib::Response& res) {
    const std::shared_ptr<Job> job = job_of(req);
    std::lock_guard lock(job->mutex);
    if (job->state != "done")
      throw BadRequest(409, "tiling job " + std::to_string(job->id) + " is " + job->state +
                                ": cut sheets are made from a finished tiling");
    if (job->sheets.empty()) job->sheets = workshop_archive(job->tiling);
    res.set_header("Content-Disposition", "attachment; filename=\"sheets-" + std::to_string(job->id) + ".tar\"");
    res.set_content(job->sheets, "application/x-tar");
  }

  std::string workshop_archive(const nlohmann::json& tiling) {
    namespace fs = std::filesystem;
    std::string scratch = (fs::temp_directory_path() / "straightstrip-sheets-XXXXXX").string();
    if (!mkdtemp(scratch.data())) throw std::runtime_error("cannot make a temporary folder for the cut sheets");
    try {
      const std::string dir = (fs::path(scratch) / "sheets").string();
      write_workshop(dir, raw_, topology_, tiling, WorkshopOptions{});
      std::string archive = tar_archive(folder_files(dir), std::time(nullptr));
      fs::remove_all(scratch);
      return archive;
    } catch (const InputError& e) {
      fs::remove_all(scratch);
      throw BadRequest(422, std::string("the cut sheets of this tiling cannot be made: ") + e.what());
    } catch (...) {
      fs::remove_all(scratch);
      throw;
    }
  }

  void cancel(const httplib::Request& req, httplib::Response& res) {
    const std::shared_ptr<Job> job = job_of(req);
    job->cancel = true;
    std::lock_guard lock(job->mutex);
    answer(res, 200, {{"job", job->id}, {"state", job->state == "running" ? "cancelling" : job->state}});
  }

  struct Running {
    std::shared_ptr<Job> job;
    bool state_running() const {
      std::lock_guard lock(job->mutex);
      return job->state == "running";
    }
  };

  ServeOptions options_;
  RawMesh raw_;
  Topology topology_;
  PageMesh page_mesh_;
  double diagonal_ = 0;
  std::string page_;
  std::mutex walk_mutex_, exact_mutex_, jobs_mutex_;
  std::tuple<std::unique_ptr<Mesh<DoubleKernel>>, std::unique_ptr<Mesh<ExactKernel>>> meshes_;
  std::map<int, std::shared_ptr<Job>> jobs_;
  std::optional<Running> running_;
  std::thread worker_;
  int last_job_ = 0;
};

}  // namespace

int serve(const ServeOptions& options, std::ostream& out, std::ostream& err) {
  Server server(options);
  return server.run(out, err);
}

}  // namespace straightstrip::view
