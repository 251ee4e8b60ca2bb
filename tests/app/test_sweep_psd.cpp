// `trackdyn sweep --method psd` (docs/statistics.md): the Monte Carlo table's columns, the seed
// range noted as not used, the contact-loss warning in the printout and in sweep.json, and a bad
// --method refused.
#include "cli_helpers.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using namespace trackdyn;
using Catch::Matchers::Contains;

namespace {
std::string read_text(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
const std::string mc_case = std::string(TRACKDYN_SOURCE_DIR) + "/cases/sweep_montecarlo.ini";
} // namespace

TEST_CASE("sweep --method psd: the Monte Carlo table's columns, one row per speed and metric",
          "[sweep][psd]") {
    const auto out = test::temp_path("sweep_psd");
    const auto r = test::run_trackdyn("sweep " + mc_case +
                                      " --vary vehicle.speed=200km/h,350km/h --vary "
                                      "irregularity.seed=seeds:1..3 --method psd -q --out " +
                                      out.string());
    INFO(r.output);
    REQUIRE(r.code == 0);
    CHECK_THAT(r.output, Contains("irregularity.seed=seeds:1..3 is not used"));
    const std::string t = read_text(out / "statistics.csv");
    const std::string header =
        "vehicle.speed,metric,n,mean,se_mean,std,se_std,mean+1std,se_mean+1std,mean+2std,"
        "se_mean+2std,mean+3std,se_mean+3std,p50,se_p50,p90,se_p90,p95,se_p95,p99,se_p99\n";
    CHECK(t.substr(0, header.size()) == header);              // the columns of docs/sweep.md
    CHECK(std::count(t.begin(), t.end(), '\n') == 1 + 2 * 7); // 7 metrics per speed
    CHECK_THAT(t, Contains("350km/h,contact_force_max_N,0,"));
    CHECK(fs::exists(out / "psd.csv"));
    const auto j = nlohmann::json::parse(read_text(out / "sweep.json"));
    CHECK(j["method"] == "psd");
    REQUIRE(j["groups"].size() == 2);
    // Faster is rougher: the contact force's sigma grows with speed on this spectrum.
    const double s200 = j["groups"][0]["loads"]["contact_force_max_N"]["sigma"];
    const double s350 = j["groups"][1]["loads"]["contact_force_max_N"]["sigma"];
    CHECK(s350 > 1.5 * s200);
    CHECK_FALSE(j["groups"][1]["contact_loss_risk"].get<bool>());
    // At 350 km/h the smooth-track run needs more than ten bays of approach to settle (9.7 m on
    // 0.6 m bays): the sleeper-passing part must come from a settled run, with no warning.
    CHECK_THAT(r.output, !Contains("did not settle"));
}

TEST_CASE("sweep --method psd: contact loss is warned about and a bad method refused",
          "[sweep][psd]") {
    const auto out = test::temp_path("sweep_psd_loss");
    const auto r = test::run_trackdyn("sweep " + mc_case +
                                      " --vary vehicle.speed=350km/h --set irregularity.scale=4 "
                                      "--method psd -q --out " +
                                      out.string());
    INFO(r.output);
    REQUIRE(r.code == 0);
    CHECK_THAT(r.output, Contains("warning:") && Contains("lose contact"));
    const auto j = nlohmann::json::parse(read_text(out / "sweep.json"));
    CHECK(j["groups"][0]["contact_loss_risk"].get<bool>());
    CHECK(!j["warnings"].empty());

    const auto bad = test::run_trackdyn("sweep " + mc_case +
                                        " --vary vehicle.speed=350km/h --method exact -q --out " +
                                        test::temp_path("sweep_psd_bad").string());
    CHECK(bad.code == 2);
    CHECK_THAT(bad.output, Contains("--method 'exact'") && Contains("montecarlo or psd"));
}
