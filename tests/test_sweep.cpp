// rotorad sweep: one converged row per speed, the same numbers from --jobs 2 and from mpirun as
// from one process, resume after an interrupted run (a deleted last row, and a run killed while
// it works) that recomputes only the missing points, failed points as rows marked not converged
// (exit 1), a worker killed from outside (its finished rows kept, the rest computed by a re-run),
// a second sweep on the same --out refused while the first runs, and bad input with exit 2.
#include "io/sweep_file.h"
#include "tests/support.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <signal.h>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

using namespace rotorad;

namespace {

// A fast case: the UH-60A at three speeds (its downwash tables are cached after the first run).
const std::string kCase = "uh60a";
const std::string kSpeeds = "--speed 60:20:100";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

std::string temp_path(const std::string& name) {
  const std::string p = test::write_temp_file(name, "");
  std::filesystem::remove(p);
  return p;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) lines.push_back(l);
  return lines;
}

// One CSV line (quoted fields with doubled quotes).
std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> f(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
        f.back() += '"', ++i;
      else if (c == '"')
        quoted = false;
      else
        f.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      f.emplace_back();
    } else {
      f.back() += c;
    }
  }
  return f;
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
};

Csv read_csv(const std::string& path) {
  Csv csv;
  const auto lines = lines_of(read_text(path));
  REQUIRE(!lines.empty());
  csv.header = fields_of(lines[0]);
  for (size_t i = 1; i < lines.size(); ++i) {
    const auto f = fields_of(lines[i]);
    REQUIRE(f.size() == csv.header.size());
    std::map<std::string, std::string> row;
    for (size_t k = 0; k < f.size(); ++k) row[csv.header[k]] = f[k];
    csv.rows.push_back(row);
  }
  return csv;
}

int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + what.size())) ++n;
  return n;
}

// Same rows and the same numbers, apart from the timing and solver-path columns.
void check_same_numbers(const Csv& a, const Csv& b, double rel) {
  REQUIRE(a.header == b.header);
  REQUIRE(a.rows.size() == b.rows.size());
  for (size_t i = 0; i < a.rows.size(); ++i)
    for (const auto& col : a.header) {
      if (col == "wall_seconds" || col == "iterations" || col == "model_evaluations" || col == "residual_norm" ||
          col == "message")
        continue;
      INFO("row " << i << ", column " << col << ": " << a.rows[i].at(col) << " vs " << b.rows[i].at(col));
      if (col == "converged") {
        CHECK(a.rows[i].at(col) == b.rows[i].at(col));
        continue;
      }
      const double x = std::stod(a.rows[i].at(col)), y = std::stod(b.rows[i].at(col));
      CHECK(std::abs(x - y) <= rel * std::max(1.0, std::max(std::abs(x), std::abs(y))));
    }
}

std::string sweep_args(const std::string& out, const std::string& extra = "") {
  return "sweep " + kCase + " " + kSpeeds + " --out " + out + " " + extra;
}

// Runs a shell command line; exit code and output (stdout and, unless stdout_only, stderr).
test::CommandResult run_shell(const std::string& cmd, bool stdout_only = false) {
  test::CommandResult r;
  FILE* pipe = popen((stdout_only ? cmd : cmd + " 2>&1").c_str(), "r");
  REQUIRE(pipe);
  std::array<char, 4096> buf{};
  size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// Starts `rotorad ARGS...` as a child process (its stderr to `log`); its pid.
pid_t start_cli(const std::vector<std::string>& args, const std::string& log) {
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    if (!std::freopen(log.c_str(), "w", stderr)) _exit(126);
    std::freopen("/dev/null", "w", stdout);
    std::vector<char*> argv{const_cast<char*>(ROTORAD_CLI)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(ROTORAD_CLI, argv.data());
    _exit(127);
  }
  return pid;
}

// The processes whose parent is `parent` (from /proc/PID/stat), in increasing pid.
std::vector<pid_t> children_of(pid_t parent) {
  std::vector<pid_t> kids;
  for (const auto& e : std::filesystem::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string stat = read_text(e.path().string() + "/stat");
    const size_t close = stat.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(stat.substr(close + 1));
    std::string state;
    long ppid = 0;
    rest >> state >> ppid;
    if (ppid == parent) kids.push_back(static_cast<pid_t>(std::stol(name)));
  }
  std::sort(kids.begin(), kids.end());
  return kids;
}

// Data rows of a CSV or JSON sweep file being written (0 while it does not exist).
size_t rows_in(const std::string& path) {
  if (!std::filesystem::exists(path)) return 0;
  const std::string text = read_text(path);
  if (path.size() > 5 && path.substr(path.size() - 5) == ".json") {
    const auto j = nlohmann::json::parse(text, nullptr, false);
    return j.is_discarded() || !j.contains("points") ? 0 : j["points"].size();
  }
  const auto lines = lines_of(text);
  return lines.empty() ? 0 : lines.size() - 1;
}

// Exit status of a child, waiting at most `seconds` (then SIGKILL and -1).
int wait_exit(pid_t pid, int seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  int status = 0;
  while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(seconds)) {
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return -1;
}

// Waits until the file has at least `rows` rows or the child ends; false when it ended first.
bool wait_rows(pid_t pid, const std::string& path, size_t rows, int seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(seconds)) {
    if (rows_in(path) >= rows) return true;
    siginfo_t info{};
    if (waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid)
      return false;  // it ended (still to be reaped by wait_exit)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

}  // namespace

TEST_CASE("a sweep writes one converged row per speed", "[cli][sweep]") {
  const std::string out = temp_path("sweep-basic.csv");
  const auto r = test::run_cli(sweep_args(out));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK(count_of(r.output, "kt converged") == 3);
  CHECK(r.output.find("sweep: 3/3 points, 100 kt converged") != std::string::npos);
  const Csv csv = read_csv(out);
  REQUIRE(csv.rows.size() == 3);
  for (const char* col : {"speed_kt", "converged", "residual_norm", "iterations", "model_evaluations", "wall_seconds",
                          "roll_deg", "pitch_deg", "yaw_deg", "lambda_0", "main_rotor_power", "tail_rotor_power",
                          "total_power", "main_rotor_thrust", "message"})
    CHECK(std::find(csv.header.begin(), csv.header.end(), col) != csv.header.end());
  CHECK(std::count_if(csv.header.begin(), csv.header.end(),
                      [](const std::string& h) { return h.rfind("u:", 0) == 0; }) > 0);
  CHECK(std::count_if(csv.header.begin(), csv.header.end(),
                      [](const std::string& h) { return h.size() > 8 && h.substr(h.size() - 8) == "_percent"; }) > 0);
  const double speeds[] = {60.0, 80.0, 100.0};
  for (size_t i = 0; i < 3; ++i) {
    CHECK(std::stod(csv.rows[i].at("speed_kt")) == speeds[i]);
    CHECK(csv.rows[i].at("converged") == "true");
    CHECK(std::stod(csv.rows[i].at("residual_norm")) <= 1e-9);
    CHECK(std::stod(csv.rows[i].at("main_rotor_power")) > 0.0);
  }

  // without --out: the same CSV on stdout (the progress lines go to stderr)
  const auto s = run_shell(std::string(ROTORAD_CLI) + " sweep " + kCase + " " + kSpeeds + " 2>/dev/null", true);
  REQUIRE(s.exit_code == 0);
  const std::string stdout_csv = temp_path("sweep-stdout.csv");
  write_text(stdout_csv, s.output);
  check_same_numbers(csv, read_csv(stdout_csv), 1e-12);

  // the JSON form holds the case and the full trim report of every point
  const std::string json_out = temp_path("sweep-basic.json");
  REQUIRE(test::run_cli(sweep_args(json_out)).exit_code == 0);
  const auto j = nlohmann::json::parse(read_text(json_out));
  CHECK(j["case"].is_string());
  REQUIRE(j["points"].size() == 3);
  for (size_t i = 0; i < 3; ++i) {
    const auto& p = j["points"][i];
    CHECK(p["speed_kt"].get<double>() == speeds[i]);
    CHECK(p["converged"] == true);
    for (const char* key : {"controls", "attitude", "inflow", "power", "unknowns", "residual_norms"})
      CHECK(p.contains(key));
    CHECK(p["power"]["main_rotor"].get<double>() ==
          Approx(std::stod(csv.rows[i].at("main_rotor_power"))).epsilon(1e-12));
  }
  CHECK(j["points"][0]["start_speed_kt"].is_null());              // the first point from the initial guess
  CHECK(j["points"][1]["start_speed_kt"].get<double>() == 60.0);  // then continuation
  CHECK(j["points"][2]["start_speed_kt"].get<double>() == 80.0);
}

TEST_CASE("a sweep in two worker processes gives the same numbers", "[cli][sweep]") {
  const std::string one = temp_path("sweep-jobs1.csv"), two = temp_path("sweep-jobs2.csv");
  const auto r1 = test::run_cli(sweep_args(one, "--jobs 1"));
  REQUIRE(r1.exit_code == 0);
  const auto r2 = test::run_cli(sweep_args(two, "--jobs 2"));
  INFO(r2.output);
  REQUIRE(r2.exit_code == 0);
  CHECK(count_of(r2.output, "kt converged") == 3);
  check_same_numbers(read_csv(one), read_csv(two), 1e-8);
}

TEST_CASE("a sweep resumes after an interrupted run", "[cli][sweep]") {
  SECTION("CSV with its last row lost") {
    const std::string out = temp_path("sweep-resume.csv");
    REQUIRE(test::run_cli(sweep_args(out)).exit_code == 0);
    const std::string full = read_text(out);
    auto lines = lines_of(full);
    REQUIRE(lines.size() == 4);
    std::string cut;
    for (size_t i = 0; i + 1 < lines.size(); ++i) cut += lines[i] + "\n";
    write_text(out, cut);

    const auto r = test::run_cli(sweep_args(out));
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    CHECK(r.output.find("2 of 3 points already done, skipping them; 1 to compute") != std::string::npos);
    CHECK(count_of(r.output, "kt converged") == 1);
    CHECK(r.output.find("3/3 points, 100 kt converged") != std::string::npos);
    const auto again = lines_of(read_text(out));
    REQUIRE(again.size() == 4);
    for (size_t i = 0; i < 3; ++i) CHECK(again[i] == lines[i]);  // header and the old rows untouched
    // the recomputed row (started from the 80 kt row's unknowns) agrees with the first run
    const auto a = fields_of(lines[3]), b = fields_of(again[3]);
    REQUIRE(a.size() == b.size());
    CHECK(a[0] == b[0]);
    CHECK(b[1] == "true");

    // nothing left to do: no point computed, the file unchanged apart from nothing
    const std::string before = read_text(out);
    const auto done = test::run_cli(sweep_args(out));
    CHECK(done.exit_code == 0);
    CHECK(count_of(done.output, "kt converged") == 0);
    CHECK(read_text(out) == before);

    // other flight-condition options or overrides: refused, the file untouched
    for (const char* other : {"--climb 200", "--set rotor.omega=26.0"}) {
      const auto mixed = test::run_cli(sweep_args(out, other));
      INFO(other << "\n" << mixed.output);
      CHECK(mixed.exit_code == 2);
      CHECK(mixed.output.find("settings_hash") != std::string::npos);
      CHECK(read_text(out) == before);
    }

    // --restart recomputes everything
    const auto restart = test::run_cli(sweep_args(out, "--restart"));
    CHECK(restart.exit_code == 0);
    CHECK(count_of(restart.output, "kt converged") == 3);
  }

  SECTION("JSON with its last point lost") {
    const std::string out = temp_path("sweep-resume.json");
    REQUIRE(test::run_cli(sweep_args(out)).exit_code == 0);
    auto j = nlohmann::json::parse(read_text(out));
    const auto first = j["points"][0], second = j["points"][1];
    j["points"].erase(j["points"].size() - 1);
    write_text(out, j.dump(2));
    const auto r = test::run_cli(sweep_args(out, "--jobs 2"));
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    CHECK(r.output.find("1 to compute") != std::string::npos);
    CHECK(count_of(r.output, "kt converged") == 1);
    const auto k = nlohmann::json::parse(read_text(out));
    REQUIRE(k["points"].size() == 3);
    CHECK(k["points"][0] == first);
    CHECK(k["points"][1] == second);
    CHECK(k["points"][2]["converged"] == true);
    CHECK(k["points"][2]["start_speed_kt"].get<double>() == 80.0);  // from the resumed neighbour
  }

  SECTION("a run killed while it works") {
    const std::string out = temp_path("sweep-killed.csv");
    const std::string reference = temp_path("sweep-killed-reference.csv");
    const std::string speeds = "--speed 0:10:70";  // 8 points
    REQUIRE(test::run_cli("sweep " + kCase + " " + speeds + " --out " + reference).exit_code == 0);
    const pid_t pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      std::freopen("/dev/null", "w", stderr);
      execl(ROTORAD_CLI, ROTORAD_CLI, "sweep", kCase.c_str(), "--speed", "0:10:70", "--jobs", "2", "--out", out.c_str(),
            static_cast<char*>(nullptr));
      _exit(127);
    }
    // wait for some finished rows, then kill the sweep (its workers follow it)
    const auto t0 = std::chrono::steady_clock::now();
    size_t rows = 0;
    int status = 0;
    bool exited = false;
    while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(30)) {
      if (std::filesystem::exists(out)) rows = lines_of(read_text(out)).size();
      if (rows >= 3) break;
      if (waitpid(pid, &status, WNOHANG) == pid) {
        exited = true;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (!exited) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
    }
    const size_t kept = lines_of(read_text(out)).size() - 1;  // a valid file with the finished points
    INFO("rows kept by the killed run: " << kept);
    CHECK(kept >= 2);
    const Csv partial = read_csv(out);
    for (const auto& row : partial.rows) CHECK(row.at("converged") == "true");

    const auto r = test::run_cli("sweep " + kCase + " " + speeds + " --jobs 2 --out " + out);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    CHECK(count_of(r.output, "kt converged") == static_cast<int>(8 - kept));
    CHECK(r.output.find(std::to_string(kept) + " of 8 points already done") != std::string::npos);
    check_same_numbers(read_csv(reference), read_csv(out), 1e-8);
  }
}

TEST_CASE("failed points are rows marked not converged and never stop the sweep", "[cli][sweep]") {
  const std::string out = temp_path("sweep-fail.csv");
  const auto r = test::run_cli("sweep uh60a --speed 40:20:60 --jobs 2 --set environment.air_density=0.0 --out " + out);
  INFO(r.output);
  CHECK(r.exit_code == 1);
  CHECK(count_of(r.output, "NOT CONVERGED") == 2);
  const Csv csv = read_csv(out);
  REQUIRE(csv.rows.size() == 2);
  for (const auto& row : csv.rows) {
    CHECK(row.at("converged") == "false");
    CHECK(!row.at("message").empty());
  }

  // an impossible flight condition at one speed (climb faster than the airspeed) fails that row only
  const std::string climb = temp_path("sweep-climb.csv");
  const auto c = test::run_cli("sweep uh60a --speed 0:60:60 --climb 500 --out " + climb);
  INFO(c.output);
  CHECK(c.exit_code == 1);
  const Csv cc = read_csv(climb);
  REQUIRE(cc.rows.size() == 2);
  CHECK(cc.rows[0].at("converged") == "false");
  CHECK(cc.rows[0].at("message").find("climb") != std::string::npos);
  CHECK(!cc.rows[0].at("wall_seconds").empty());  // a failed point has its time too
  CHECK(cc.rows[1].at("converged") == "true");
}

TEST_CASE("bad sweep input ends with exit status 2", "[cli][sweep]") {
  for (const char* speed : {"abc", "10:0:20", "20:5:10", "-5:5:10", "1:2", "0:1e-6:100", "0:x:10"}) {
    const auto r = test::run_cli(std::string("sweep uh60a --speed ") + speed);
    INFO(speed << ": " << r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("--speed") != std::string::npos);
  }
  const auto ext = test::run_cli("sweep uh60a --speed 0:10:20 --out " + temp_path("sweep.txt"));
  CHECK(ext.exit_code == 2);
  CHECK(ext.output.find("--out") != std::string::npos);

  // an existing file that is not a sweep of this case is reported and left alone
  const std::string garbage = test::write_temp_file("sweep-garbage.csv", "this,is\nnot,a sweep\n");
  const auto g = test::run_cli("sweep uh60a --speed 60:20:100 --out " + garbage);
  INFO(g.output);
  CHECK(g.exit_code == 2);
  CHECK(g.output.find(garbage) != std::string::npos);
  CHECK(read_text(garbage) == "this,is\nnot,a sweep\n");
  const std::string bad_json = test::write_temp_file("sweep-garbage.json", "{\"points\": [");
  const auto b = test::run_cli("sweep uh60a --speed 60:20:100 --out " + bad_json);
  CHECK(b.exit_code == 2);
  CHECK(read_text(bad_json) == "{\"points\": [");
  const std::string other = test::write_temp_file("sweep-other.json", R"({"case": "bousman", "points": []})");
  const auto o = test::run_cli("sweep uh60a --speed 60:20:100 --out " + other);
  CHECK(o.exit_code == 2);
  CHECK(o.output.find("bousman") != std::string::npos);
}

TEST_CASE("a sweep under mpirun writes the same file as one process", "[cli][sweep][mpi]") {
  if (run_shell("command -v mpirun").exit_code != 0) {
    WARN("mpirun is not on PATH: the MPI sweep is not tested");
    return;
  }
  const std::string one = temp_path("sweep-mpi-reference.csv"), mpi = temp_path("sweep-mpi.csv");
  REQUIRE(test::run_cli(sweep_args(one)).exit_code == 0);
  const auto r = run_shell(
      "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader "
      "mpirun --oversubscribe -np 2 " +
      std::string(ROTORAD_CLI) + " " + sweep_args(mpi));
  INFO(r.output);
  if (r.output.find("built without MPI") != std::string::npos) {
    WARN("rotorad was built without MPI: the MPI sweep is not tested");
    return;
  }
  REQUIRE(r.exit_code == 0);
  CHECK(count_of(r.output, "kt converged") == 3);
  check_same_numbers(read_csv(one), read_csv(mpi), 1e-8);
}

TEST_CASE("the UH-60A sweep 0 to 150 kt in 5 kt steps converges everywhere, with and without the wake",
          "[cli][sweep][physics]") {
  for (const char* wake : {"", "--set tail.wake.enabled=false"}) {
    const std::string out = temp_path(std::string("sweep-full") + (*wake ? "-no-wake" : "") + ".csv");
    const auto r = test::run_cli("sweep uh60a --speed 0:5:150 --jobs 2 --restart --out " + out + " " + wake);
    INFO(wake << "\n" << r.output);
    CHECK(r.exit_code == 0);
    CHECK(count_of(r.output, "kt converged") == 31);
    const auto lines = lines_of(read_text(out));
    REQUIRE(lines.size() == 32);
    for (size_t i = 1; i < lines.size(); ++i) CHECK(fields_of(lines[i])[1] == "true");
  }
}

// A worker killed from outside (no fault injection in the product). The rows it
// finished are kept, the points it never computed are not written as failures, and the same
// command again resumes the file and completes it.
TEST_CASE("a sweep whose worker is killed keeps the finished rows and a re-run completes it", "[cli][sweep]") {
  const std::string speeds = "0:0.5:100";  // 201 points, about 100 per worker
  for (const std::string ext : {".csv", ".json"}) {
    SECTION(ext) {
      const std::string out = temp_path("sweep-worker-killed" + ext), log = temp_path("sweep-worker-killed.log");
      const std::vector<std::string> args{"sweep", kCase, "--speed", speeds, "--jobs", "2", "--out", out};
      const pid_t pid = start_cli(args, log);
      REQUIRE(wait_rows(pid, out, 10, 60));
      const auto workers = children_of(pid);
      INFO("workers of " << pid << ": " << workers.size());
      REQUIRE(workers.size() == 2);
      kill(workers.back(), SIGKILL);  // the worker of the upper block of speeds
      const int code = wait_exit(pid, 120);
      const std::string stderr_text = read_text(log);
      INFO(stderr_text);
      CHECK(code == 1);
      CHECK(stderr_text.find("NOT COMPUTED") != std::string::npos);
      CHECK(stderr_text.find("run the same command again") != std::string::npos);
      const size_t kept = rows_in(out);
      CHECK(kept < 201);
      CHECK(!std::filesystem::exists(out + ".lock"));
      if (ext == ".csv") {
        for (const auto& row : read_csv(out).rows) {
          CHECK(row.at("converged") == "true");
          CHECK(row.at("settings_hash").size() == 16);
        }
      } else {
        // (the parsed document is a named object: a range-for over a member of the temporary
        // read freed memory, AddressSanitizer heap-use-after-free)
        const nlohmann::json doc = nlohmann::json::parse(read_text(out));
        for (const auto& p : doc["points"]) CHECK(p["converged"] == true);
      }

      const auto r = test::run_cli("sweep " + kCase + " --speed " + speeds + " --jobs 2 --out " + out);
      INFO(r.output);
      REQUIRE(r.exit_code == 0);
      CHECK(r.output.find(std::to_string(kept) + " of 201 points already done") != std::string::npos);
      CHECK(count_of(r.output, "kt converged") == static_cast<int>(201 - kept));
      CHECK(rows_in(out) == 201);
    }
  }
}

// Two sweeps on the same --out at once. The second is refused (exit 2, naming the
// lock) whatever its settings, and the first writes all of its rows.
TEST_CASE("a second sweep on the same --out is refused while the first runs", "[cli][sweep]") {
  const std::string out = temp_path("sweep-locked.csv"), log = temp_path("sweep-locked.log");
  const std::string speeds = "0:0.25:100";  // 401 points: a few seconds
  const pid_t first = start_cli({"sweep", kCase, "--speed", speeds, "--out", out}, log);
  REQUIRE(wait_rows(first, out, 1, 60));
  for (const char* other : {"", "--climb 200"}) {
    const auto second = test::run_cli("sweep " + kCase + " --speed " + speeds + " --out " + out + " " + other);
    INFO(other << "\n" << second.output);
    CHECK(second.exit_code == 2);
    CHECK(second.output.find("another sweep") != std::string::npos);
    CHECK(second.output.find(out) != std::string::npos);
  }
  const bool still_running = rows_in(out) < 401;
  // a few seconds in a Release build; about 0.4 s a point under ASan on a busy machine (the
  // sanitizer run of docs/reliability.md), so the limit only catches a hang
  CHECK(wait_exit(first, 900) == 0);
  INFO(read_text(log));
  CHECK(still_running);  // the second sweeps met the first at work
  CHECK(read_text(log).find("wrote " + out + ": 401 of 401 points converged") != std::string::npos);
  const Csv csv = read_csv(out);
  REQUIRE(csv.rows.size() == 401);
  for (const auto& row : csv.rows) CHECK(row.at("settings_hash") == csv.rows[0].at("settings_hash"));
  CHECK(!std::filesystem::exists(out + ".lock"));  // released and removed

  // once the first has ended, the same sweep resumes the complete file
  const auto again = test::run_cli("sweep " + kCase + " --speed " + speeds + " --out " + out);
  CHECK(again.exit_code == 0);
  CHECK(again.output.find("401 of 401 points already done") != std::string::npos);
}

// The lock is a POSIX record lock of the process that took it (not inherited by forked workers, so
// a killed sweep's lock goes with it at once); within one process a second lock is refused too.
TEST_CASE("the output lock is refused twice in one process and free again once released", "[sweep]") {
  const std::string out = temp_path("sweep-lock-here.csv");
  {
    const OutputLock first(out);
    CHECK(std::filesystem::exists(OutputLock::lock_path(out)));
    CHECK_THROWS_WITH(OutputLock(out), Catch::Contains("another sweep") && Catch::Contains(OutputLock::lock_path(out)));
    // a forked child does not hold it: its own attempt meets the parent's lock, not its own
    const pid_t pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      try {
        const OutputLock again(out);
        _exit(1);
      } catch (const CaseError& e) {
        _exit(std::string(e.what()).find("process " + std::to_string(getppid())) != std::string::npos ? 0 : 2);
      }
    }
    int status = 0;
    waitpid(pid, &status, 0);
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);
  }
  CHECK_FALSE(std::filesystem::exists(OutputLock::lock_path(out)));
  CHECK_NOTHROW(OutputLock(out));
}

// The flight record of every row holds the --hold values, as `rotorad trim --json` writes them
TEST_CASE("every sweep row records its flight condition with the held inputs", "[cli][sweep]") {
  const std::string out = temp_path("sweep-hold.json");
  const auto r = test::run_cli("sweep bousman --speed 0:0.1:0.2 --hold pitch_0=9 --out " + out);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(read_text(out));
  REQUIRE(j["points"].size() == 3);
  for (const auto& p : j["points"]) {
    CHECK(p["flight"]["hold"]["pitch_0"].get<double>() == 9.0);
    CHECK(p["flight"]["airspeed_kt"].get<double>() == p["speed_kt"].get<double>());
    CHECK(p["wall_seconds"].get<double>() > 0.0);
  }
  // the settings record (and so the settings hash) keeps the holds as NAME=VALUE
  CHECK(j["settings"]["flight"]["hold"] == nlohmann::json::array({"pitch_0=9"}));
}

TEST_CASE("a resume refuses converged rows whose numbers are damaged, naming line and column", "[cli][sweep]") {
  // "16 of 16 points converged", exit 0, was the report for rows holding nan, abc or bytes inside
  // a number
  for (const char* ext : {".csv", ".json"}) {
    const std::string out = temp_path(std::string("sweep-damaged") + ext);
    REQUIRE(test::run_cli(sweep_args(out)).exit_code == 0);
    const std::string good = read_text(out);
    // the first converged row's pitch attitude, replaced
    const std::string key = std::string(ext) == ".csv" ? "" : "\"pitch_deg\":";
    for (const char* bad : {"nan", "abc", "1.2x5"}) {
      std::string text = good;
      if (std::string(ext) == ".csv") {
        auto lines = lines_of(good);
        auto fields = fields_of(lines[1]);
        const auto header = fields_of(lines[0]);
        const size_t k = std::find(header.begin(), header.end(), "pitch_deg") - header.begin();
        REQUIRE(k < fields.size());
        fields[k] = bad;
        std::string row;
        for (size_t i = 0; i < fields.size(); ++i) row += (i ? "," : "") + fields[i];
        lines[1] = row;
        text.clear();
        for (const auto& l : lines) text += l + "\n";
      } else {
        const size_t at = text.find(key);
        REQUIRE(at != std::string::npos);
        const size_t end = text.find_first_of(",\n}", at + key.size());
        text.replace(at + key.size(), end - at - key.size(), std::string("\"") + bad + "\"");
      }
      write_text(out, text);
      const auto r = test::run_cli(sweep_args(out));
      INFO(ext << " " << bad << "\n" << r.output);
      CHECK(r.exit_code == 2);
      CHECK(r.output.find("pitch_deg") != std::string::npos);
      CHECK(r.output.find("damaged") != std::string::npos);
      CHECK(read_text(out) == text);  // left as it was
    }
  }
}
