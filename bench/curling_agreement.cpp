// curling_agreement: the SoA backend against Box2D on what the experiment
// sees, the final ball positions of a set of genomes (the study behind the
// agreement table of docs/tasks/curling.md, "Agreement on what the experiment sees").
//   curling_agreement [--random N] [--seed S] [--threads T] [--golden FILE] [--math exact|fast]
// evaluates the golden genomes, N random N(0, 1) genomes and N random
// N(0, 2.5^2) genomes (clipped to [-5, 5]) on both backends and prints one
// Markdown row per set and backend, then how far apart the two backends put
// the same genome's ball. --math sets the SoA backend's (Box2D, the
// reference, stays exact).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "algorithms/genome_ops.hpp"
#include "cli/named_option.hpp"
#include "engine/random.hpp"
#include "experiment/run/version.hpp"
#include "tasks/curling/curling_evaluator.hpp"
#include "tasks/curling/outcome_statistics.hpp"

namespace {

using namespace serene;
using namespace serene::curling;

// The g0..g93 columns of a golden file.
GenomeMatrix read_golden_genomes(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string line, cell;
  std::getline(in, line);
  std::size_t first_gene = 0;
  {
    std::istringstream header(line);
    for (std::size_t c = 0; std::getline(header, cell, ','); ++c)
      if (cell == "g0") first_gene = c;
  }
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    rows.emplace_back();
    for (std::size_t c = 0; std::getline(row, cell, ','); ++c)
      if (c >= first_gene) rows.back().push_back(std::stod(cell));
  }
  GenomeMatrix genomes(rows.size(), kNetwork.genome_size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (rows[r].size() != genomes.genome_size()) throw std::runtime_error(path + ": wrong number of genes");
    for (std::size_t g = 0; g < rows[r].size(); ++g) genomes.row(r)[g] = rows[r][g];
  }
  return genomes;
}

void report(const char* set, const GenomeMatrix& genomes, int threads, MathMode soa_math) {
  Evaluations outcomes[2];
  double seconds[2];
  const Backend backends[2] = {Backend::box2d, Backend::soa};
  ProblemInfo problem;
  for (int b = 0; b < 2; ++b) {
    CurlingSettings settings;
    settings.backend = backends[b];
    settings.threads = threads;
    if (backends[b] == Backend::soa) settings.math = soa_math;
    CurlingEvaluator evaluator(settings);
    problem = evaluator.problem();
    const auto begin = std::chrono::steady_clock::now();
    evaluator.evaluate(genomes, outcomes[b]);
    seconds[b] = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  }
  std::size_t same_cell = 0, close = 0;
  const double cell = (kBdUpper - kBdLower) / 50;
  for (std::size_t i = 0; i < genomes.rows(); ++i) {
    const double dx = outcomes[0].bd[2 * i] - outcomes[1].bd[2 * i], dy = outcomes[0].bd[2 * i + 1] - outcomes[1].bd[2 * i + 1];
    close += std::hypot(dx, dy) < 0.1;
    same_cell += std::floor((outcomes[0].bd[2 * i] - kBdLower) / cell) == std::floor((outcomes[1].bd[2 * i] - kBdLower) / cell) &&
                 std::floor((outcomes[0].bd[2 * i + 1] - kBdLower) / cell) == std::floor((outcomes[1].bd[2 * i + 1] - kBdLower) / cell);
  }
  for (int b = 0; b < 2; ++b) {
    const OutcomeStatistics s = outcome_statistics(outcomes[b], problem);
    const std::string backend = name_of(kBackends, backends[b]) +
                                (backends[b] == Backend::soa && soa_math == MathMode::fast ? " (--math fast)" : "");
    std::printf("| %s | %zu | %s | %.4f | %.4f | %.3f | %.3f | %.3f | %.1f |\n", set, s.episodes, backend.c_str(),
                s.rewarded_share[0], s.rewarded_share[1], s.coverage, s.untouched_share, s.wall_share,
                genomes.rows() / seconds[b]);
  }
  std::printf("| %s | | both | shared cells %.3f | | same cell %.3f | within 0.1 %.3f | | |\n", set,
              shared_cells(outcomes[0], outcomes[1], problem), double(same_cell) / genomes.rows(),
              double(close) / genomes.rows());
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t random_count = 2000;
  unsigned seed = 2021;
  int threads = 2;
  std::string golden = SERENE_CURLING_GOLDEN;
  MathMode soa_math = MathMode::exact;
  CLI::App app{"curling_agreement: the SoA backend against Box2D on the final ball positions"};
  app.add_option("--random", random_count, "Random genomes of each spread")->capture_default_str();
  app.add_option("--seed", seed, "Seed of the random genomes")->capture_default_str();
  app.add_option("--threads", threads, "Threads")->check(CLI::Range(1, 256))->capture_default_str();
  app.add_option("--golden", golden, "Golden file whose genomes come first")->capture_default_str();
  add_named_option(app, "--math", soa_math, kMathModes, "The SoA backend's exp and sincos (Box2D stays exact)");
  app.set_version_flag("--version", version_line("curling_agreement"), "Print the version (and the build's git commit) and exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    return 0;
  } catch (const CLI::CallForVersion& version) {
    std::printf("%s\n", version.what());
    return 0;
  } catch (const CLI::ParseError& error) {  // one line and exit code 2, as the task binaries
    std::fprintf(stderr, "curling_agreement: error: %s\n", error.what());
    return 2;
  }
  try {
    std::printf("| genomes | count | backend | rewarded area 0 | rewarded area 1 | coverage | untouched | against a wall | episodes/s |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    report("golden", read_golden_genomes(golden), threads, soa_math);
    Random random(seed);
    GenomeMatrix genomes(random_count, kNetwork.genome_size());
    for (std::size_t i = 0; i < random_count; ++i) sample_genome(random, genomes.row(i), genomes.genome_size());
    report("random N(0,1)", genomes, threads, soa_math);
    // Wider genomes, the golden protocol's sigma = 2.5 draws: bang-bang
    // controllers that reach the reward areas more often.
    for (std::size_t g = 0; g < random_count * genomes.genome_size(); ++g)
      genomes.data()[g] = std::clamp(2.5 * random.normal(), -kGeneLimit, kGeneLimit);
    report("random N(0,2.5^2)", genomes, threads, soa_math);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "curling_agreement: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
