#include "experiment/output/run_files.hpp"

#include <sstream>

#include "engine/bd_columns.hpp"
#include "experiment/files/csv.hpp"

namespace serene {

namespace {

// "bd_x,bd_y," (docs/cli.md) or "bd0,bd1,bd2," ...
void write_bd_header(std::ostream& out, std::size_t bd_dims) {
  for (const std::string& name : bd_column_names(bd_dims)) out << name << ',';
}

void write_bd(std::ostream& out, const double* bd, std::size_t bd_dims) {
  for (std::size_t d = 0; d < bd_dims; ++d) out << format_exact(bd[d]) << ',';
}

}  // namespace

std::string metrics_csv(const std::vector<MetricsRow>& rows, int reward_areas,
                        const std::vector<std::string>& phase_names) {
  std::ostringstream out;
  out << "evaluations,coverage,coverage_exploration,uniformity";
  for (int a = 0; a < reward_areas; ++a) out << ",max_reward_area_" << a;
  for (int a = 0; a < reward_areas; ++a) out << ",max_reward_archive_area_" << a;
  out << ",qd_score,evals_exploration";
  for (int a = 0; a < reward_areas; ++a) out << ",evals_area_" << a;
  for (const std::string& phase : phase_names) out << ",evals_phase_" << phase;
  out << '\n';
  for (const MetricsRow& row : rows) {
    out << row.evaluations << ',' << format_exact(row.coverage) << ',' << format_exact(row.coverage_exploration)
        << ',' << format_exact(row.uniformity);
    for (double reward : row.max_reward) out << ',' << format_exact(reward);
    for (double reward : row.max_reward_archive) out << ',' << format_exact(reward);
    out << ',' << format_exact(row.qd_score) << ',' << row.evals_exploration;
    for (long count : row.evals_area) out << ',' << count;
    for (long count : row.evals_phase) out << ',' << count;
    out << '\n';
  }
  return out.str();
}

std::string table_csv(const NamedTable& table) {
  std::ostringstream out;
  for (std::size_t c = 0; c < table.columns.size(); ++c) out << (c ? "," : "") << table.columns[c];
  out << '\n';
  for (const std::vector<TableCell>& row : table.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c) out << ',';
      if (const auto* number = std::get_if<double>(&row[c]))
        out << format_exact(*number);
      else if (const auto* count = std::get_if<long>(&row[c]))
        out << *count;
      else
        out << std::get<std::string>(row[c]);
    }
    out << '\n';
  }
  return out.str();
}

std::string policies_csv(const PolicySet& policies) {
  std::ostringstream out;
  for (std::size_t g = 0; g < policies.genome_size(); ++g) out << 'g' << g << ',';
  write_bd_header(out, policies.bd_dims());
  out << "reward,area,evaluation\n";
  for (std::size_t i = 0; i < policies.size(); ++i) {
    const double* genome = policies.genomes.row(i);
    for (std::size_t g = 0; g < policies.genome_size(); ++g) out << format_exact(genome[g]) << ',';
    write_bd(out, policies.bd(i), policies.bd_dims());
    out << format_exact(policies.outcomes.reward[i]) << ',' << policies.outcomes.area[i] << ','
        << policies.evaluation[i] << '\n';
  }
  return out.str();
}

std::string replay_csv_header(std::size_t bd_dims, const std::vector<std::string>& state_columns) {
  std::ostringstream out;
  write_bd_header(out, bd_dims);
  out << "reward,area";
  for (const std::string& column : state_columns) out << ',' << column;
  out << '\n';
  return out.str();
}

std::string replay_csv_rows(const Evaluations& results) {
  std::ostringstream out;
  for (std::size_t i = 0; i < results.size(); ++i) {
    write_bd(out, results.bd_of(i), results.bd_dims);
    out << format_exact(results.reward[i]) << ',' << results.area[i];
    for (std::size_t c = 0; c < results.state_columns; ++c)
      out << ',' << format_exact(results.final_state[i * results.state_columns + c]);
    out << '\n';
  }
  return out.str();
}

}  // namespace serene
