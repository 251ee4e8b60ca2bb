// Robustness end to end (docs/robustness.md): a diverging run stops with the time, step and
// quantity and leaves a clearly marked partial result; a run killed at random moments never leaves
// a truncated output; the same case gives the same bytes on every run and thread count.
#include "cli_helpers.hpp"

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <sys/types.h>
#include <thread>
#include <vector>

using Catch::Matchers::Contains;
using trackdyn::test::run_trackdyn;
using trackdyn::test::temp_path;
namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// The paper's run, shortened (2 m before the dip, 1 m after) to keep the tests fast.
const std::string short_run =
    "run cases/paper_dynamic.ini -q --set run.before=2m --set run.after=1m";

// Runs trackdyn with `env` (e.g. "OMP_NUM_THREADS=2") in front, from the source folder.
int run_env(const std::string& env, const std::string& args) {
    const std::string cmd = std::string("cd '") + TRACKDYN_SOURCE_DIR + "' && " + env + " '" +
                            TRACKDYN_BINARY + "' " + args + " >/dev/null 2>&1";
    const int st = std::system(cmd.c_str());
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

// A PNG is complete when it ends with its IEND chunk (gnuplot's bytes need not repeat exactly).
bool complete_png(const std::string& s) {
    return s.size() > 12 && s.compare(0, 4, "\x89PNG") == 0 &&
           s.compare(s.size() - 8, 4, "IEND") == 0;
}
} // namespace

TEST_CASE("a diverging run stops at the first bad state and writes a marked partial result",
          "[app][robust]") {
    // Newmark with beta = 0.01 (gamma = 0.5) is only conditionally stable: omega dt < 2.04. The
    // rail's highest element modes are far above that at the automatic dt, so the run explodes
    // although every input passes its checks.
    const auto d = temp_path("diverge");
    fs::create_directories(d);
    std::ofstream(d / "summary.json") << "{\"from\": \"an earlier run\"}\n";
    const auto r =
        run_trackdyn("run cases/paper_dynamic.ini -q --set solver.beta=0.01 --out " + d.string());
    INFO(r.output);
    CHECK(r.code == 3);
    CHECK_THAT(r.output, Contains("trackdyn: error: Newmark: the integration diverged at t = "));
    CHECK_THAT(r.output, Contains(" s (step "));
    // The quantity: a non-finite one or the exploding rail displacement.
    CHECK_THAT(r.output, Contains("rail displacement") || Contains("non-finite"));
    CHECK_THAT(r.output, Contains("PARTIAL RESULT:"));
    CHECK_THAT(r.output, Contains("partial results written, marked PARTIAL_"));
    REQUIRE(fs::exists(d / "PARTIAL_summary.json"));
    CHECK(fs::exists(d / "PARTIAL_timeseries.csv"));
    CHECK(fs::exists(d / "PARTIAL_envelope.csv"));
    CHECK(fs::exists(d / "case_used.ini"));
    // The earlier complete summary would pass for this run's: it is gone.
    CHECK_FALSE(fs::exists(d / "summary.json"));
    CHECK_FALSE(fs::exists(d / "timeseries.csv"));
    const auto j = nlohmann::json::parse(slurp(d / "PARTIAL_summary.json"));
    CHECK(j["partial"] == true);
    CHECK_THAT(j["failure"].get<std::string>(), Contains("diverged at t ="));
    // Stopped early: fewer steps than the run asks for (t_end / dt).
    const double t_end = j["t_end_s"], dt = j["dt_s"];
    CHECK(j["steps"].get<double>() < t_end / dt - 1);
    // What is kept is the run up to the last sound state: every value finite.
    std::istringstream ts(slurp(d / "PARTIAL_timeseries.csv"));
    std::string line;
    std::getline(ts, line); // header
    long rows = 0;
    bool finite = true;
    while (std::getline(ts, line)) {
        ++rows;
        std::istringstream cells(line);
        std::string c;
        while (std::getline(cells, c, ',')) finite = finite && std::isfinite(std::stod(c));
    }
    CHECK(rows >= 1);
    CHECK(finite);
    fs::remove_all(d);
}

TEST_CASE("a run killed at random moments never leaves a truncated output", "[app][robust]") {
    // A time series of every step makes the files large enough to be caught mid-write.
    const std::string args = short_run + " --set output.every=1 --out ";
    const auto ref = temp_path("kill_ref");
    const auto t0 = std::chrono::steady_clock::now();
    REQUIRE(run_env("", args + ref.string()) == 0);
    // The run's duration only spreads the kill moments over it (not an assertion on time).
    const double T = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::vector<std::string> names{"summary.json", "timeseries.csv", "envelope.csv",
                                         "case_used.ini"};
    std::map<std::string, std::string> reference;
    for (const auto& n : names) reference[n] = slurp(ref / n);
    REQUIRE(reference["timeseries.csv"].size() > 100000);

    const auto d = temp_path("kill");
    std::mt19937 rng(9); // fixed seed: the same moments on every test run
    // Half the kills before a first complete run exists, half over the complete previous files.
    std::uniform_real_distribution<double> when(0.3 * T, 1.1 * T);
    int killed = 0, complete_seen = 0;
    for (int i = 0; i < 16; ++i) {
        std::fflush(nullptr); // the child must not repeat the parent's buffered output
        const pid_t pid = ::fork();
        REQUIRE(pid >= 0);
        if (pid == 0) {
            // Its own process group, so the kill reaches gnuplot too (as Ctrl-C or a batch
            // scheduler would): an orphaned gnuplot would go on writing into the folder.
            ::setpgid(0, 0);
            if (::chdir(TRACKDYN_SOURCE_DIR) != 0) ::_exit(127);
            std::freopen("/dev/null", "w", stdout);
            std::freopen("/dev/null", "w", stderr);
            const std::string out = d.string();
            ::execl(TRACKDYN_BINARY, TRACKDYN_BINARY, "run", "cases/paper_dynamic.ini", "-q",
                    "--set", "run.before=2m", "--set", "run.after=1m", "--set", "output.every=1",
                    "--out", out.c_str(), static_cast<char*>(nullptr));
            ::_exit(127);
        }
        std::this_thread::sleep_for(std::chrono::duration<double>(when(rng)));
        ::setpgid(pid, pid); // also here: the child may not have run its own call yet
        killed += ::kill(-pid, SIGKILL) == 0;
        int status = 0;
        ::waitpid(pid, &status, 0);
        if (i == 7) REQUIRE(run_env("", args + d.string()) == 0); // a complete previous run
        if (!fs::exists(d)) continue; // killed before it made the folder: nothing to check
        for (const auto& n : names) {
            if (!fs::exists(d / n)) continue;
            INFO("kill " << i << ": " << n);
            CHECK(slurp(d / n) == reference[n]); // complete (the same case gives the same bytes)
            ++complete_seen;
        }
        for (const char* png : {"contact_force.png", "envelopes.png"})
            if (fs::exists(d / png)) CHECK(complete_png(slurp(d / png)));
        // The report inlines gnuplot's pictures, so its bytes need not repeat: it must be whole.
        if (fs::exists(d / "report.html")) {
            const std::string h = slurp(d / "report.html");
            CHECK(h.size() > 7);
            CHECK(h.compare(h.size() - 8, 8, "</html>\n") == 0);
        }
        // Nothing else but temporary files of killed writers ("NAME.tmp.PID...") and the --out
        // probe of a run killed between writing and removing it (".trackdyn-probe.PID"), as
        // docs/robustness.md says.
        for (const auto& e : fs::directory_iterator(d)) {
            const std::string f = e.path().filename().string();
            INFO(f);
            CHECK((reference.count(f) || f == "contact_force.png" || f == "envelopes.png" ||
                   f == "report.html" || f.find(".tmp.") != std::string::npos ||
                   f.rfind(".trackdyn-probe.", 0) == 0));
        }
    }
    CHECK(complete_seen > 0); // the check looked at real files
    std::error_code ec;
    fs::remove_all(ref, ec);
    fs::remove_all(d, ec);
    (void)killed;
}

TEST_CASE("the same case gives the same bytes on every run", "[app][robust]") {
    const auto a = temp_path("det_a"), b = temp_path("det_b");
    REQUIRE(run_env("", short_run + " --out " + a.string()) == 0);
    REQUIRE(run_env("", short_run + " --out " + b.string()) == 0);
    for (const char* n : {"summary.json", "timeseries.csv", "envelope.csv", "case_used.ini"}) {
        INFO(n);
        const std::string x = slurp(a / n);
        CHECK(!x.empty());
        CHECK(x == slurp(b / n));
    }
    fs::remove_all(a);
    fs::remove_all(b);
}

TEST_CASE("trackdyn receptance gives the same bytes on 1 and 2 OpenMP threads", "[app][robust]") {
    const auto a = temp_path("omp1"), b = temp_path("omp2");
    // A coarser grid and one pad keep it fast; still many frequencies per thread, so the two
    // threads interleave their work.
    const std::string args = "receptance cases/receptance_nbs.ini -q --set "
                             "receptance.points_per_decade=20 --set receptance.pads=60kN/mm --out ";
    REQUIRE(run_env("OMP_NUM_THREADS=1", args + a.string()) == 0);
    REQUIRE(run_env("OMP_NUM_THREADS=2", args + b.string()) == 0);
    int compared = 0;
    for (const auto& e : fs::directory_iterator(a)) {
        const auto n = e.path().filename();
        if (n.extension() == ".png") continue; // gnuplot's bytes, not ours
        INFO(n.string());
        CHECK(slurp(a / n) == slurp(b / n));
        ++compared;
    }
    CHECK(compared >= 3); // receptance.csv, decay_rate.csv, summary.json at least
    fs::remove_all(a);
    fs::remove_all(b);
}

TEST_CASE("geometry synth: the same seed gives the same bytes, another seed another profile",
          "[app][robust]") {
    const auto a = temp_path("syn_a"), b = temp_path("syn_b"), c = temp_path("syn_c");
    const std::string args = "geometry synth --length 500m --seed ";
    REQUIRE(run_env("", args + "7 --out " + a.string()) == 0);
    REQUIRE(run_env("", args + "7 --out " + b.string()) == 0);
    REQUIRE(run_env("", args + "8 --out " + c.string()) == 0);
    int compared = 0;
    for (const auto& e : fs::directory_iterator(a)) {
        const auto n = e.path().filename();
        if (n.extension() != ".csv") continue;
        INFO(n.string());
        CHECK(slurp(a / n) == slurp(b / n));
        CHECK(slurp(a / n) != slurp(c / n)); // the check can fail: the seed matters
        ++compared;
    }
    CHECK(compared >= 1);
    fs::remove_all(a);
    fs::remove_all(b);
    fs::remove_all(c);
}
