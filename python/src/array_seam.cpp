#include "python/src/array_seam.hpp"

#include <algorithm>
#include <cmath>

#include "experiment/files/csv.hpp"

namespace serene {

namespace {

using RowMajorDoubles = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::string shape_text(const py::array& array) {
  std::string text = "(";
  for (py::ssize_t d = 0; d < array.ndim(); ++d) text += (d ? ", " : "") + std::to_string(array.shape(d));
  return text + (array.ndim() == 1 ? ",)" : ")");
}

// `value` as a NumPy array of `ndim` dimensions whose dtype is one of `kinds`
// (NumPy's dtype kinds: 'f' float, 'i' and 'u' integers).
py::array numpy_array(const py::handle& value, const std::string& name, py::ssize_t ndim, const std::string& kinds,
                      const std::string& expected) {
  const py::array array = py::module_::import("numpy").attr("asarray")(value);
  const char kind = array.dtype().kind();
  if (kinds.find(kind) == std::string::npos)
    throw py::value_error(name + " must hold " + expected + " (got dtype " +
                          py::str(array.dtype()).cast<std::string>() + ")");
  if (array.ndim() != ndim)
    throw py::value_error(name + " must be a " + std::to_string(ndim) + "-D array (got shape " + shape_text(array) +
                          ")");
  return array;
}

RowMajorDoubles real_array(const py::handle& value, const std::string& name, py::ssize_t ndim) {
  return RowMajorDoubles::ensure(numpy_array(value, name, ndim, "fiu", "real numbers"));
}

void check_finite(const RowMajorDoubles& values, const std::string& name, std::size_t per_row) {
  const double* data = values.data();
  for (py::ssize_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(data[i]))
      throw py::value_error(name + " must be finite (row " + std::to_string(i / per_row) + " holds " +
                            std::to_string(data[i]) + ")");
}

// The largest BD the coverage grid takes (docs/choices.md: cells per axis at least 2,
// at most 2^24 cells).
constexpr std::size_t kMaxBdDims = 24;

void check_bd_dims(std::size_t dims, const std::string& name) {
  if (dims < 1 || dims > kMaxBdDims)
    throw py::value_error(name + " must have 1 to " + std::to_string(kMaxBdDims) + " dimensions (got " +
                          std::to_string(dims) + ")");
}

// std::copy_n, not memcpy, throughout: an empty array's or vector's data()
// may be null, which memcpy must not be given even for 0 bytes.
py::array_t<double> doubles_to_array(const double* values, std::vector<py::ssize_t> shape) {
  py::array_t<double> array(shape);
  std::copy_n(values, array.size(), array.mutable_data());
  return array;
}

template <typename Whole>
py::array_t<std::int64_t> wholes_to_array(const std::vector<Whole>& values) {
  py::array_t<std::int64_t> array(static_cast<py::ssize_t>(values.size()));
  std::int64_t* out = array.mutable_data();
  for (std::size_t i = 0; i < values.size(); ++i) out[i] = values[i];
  return array;
}

}  // namespace

ProblemInfo problem_from_python(long genome_size, const BdBounds& bd_bounds, int reward_areas) {
  if (genome_size < 1)
    throw py::value_error("genome_size must be at least 1 (got " + std::to_string(genome_size) + ")");
  if (reward_areas < 0) throw py::value_error("reward_areas must not be negative");
  check_bd_dims(bd_bounds.size(), "bd_bounds");
  ProblemInfo problem;
  problem.genome_size = static_cast<std::size_t>(genome_size);
  problem.reward_areas = reward_areas;
  problem.bd_lower.assign(bd_bounds.size(), 0.0);
  problem.bd_upper.assign(bd_bounds.size(), 0.0);
  for (std::size_t d = 0; d < bd_bounds.size(); ++d) {
    const auto [lower, upper] = bd_bounds[d];
    if (!std::isfinite(lower) || !std::isfinite(upper) || !(lower < upper))
      throw py::value_error("bd_bounds[" + std::to_string(d) + "] must be finite with lower < upper");
    problem.bd_lower[d] = lower;
    problem.bd_upper[d] = upper;
  }
  return problem;
}

BdBounds bd_bounds_of(const ProblemInfo& problem) {
  BdBounds bounds;
  for (std::size_t d = 0; d < problem.bd_dims(); ++d) bounds.emplace_back(problem.bd_lower[d], problem.bd_upper[d]);
  return bounds;
}

GenomeMatrix genomes_from_array(const py::handle& genomes, std::size_t genome_size) {
  const RowMajorDoubles genes = real_array(genomes, "genomes", 2);
  if (static_cast<std::size_t>(genes.shape(1)) != genome_size)
    throw py::value_error("genomes must have " + std::to_string(genome_size) + " genes per row (got shape " +
                          shape_text(genes) + ")");
  check_finite(genes, "genomes", genome_size);
  GenomeMatrix matrix(static_cast<std::size_t>(genes.shape(0)), genome_size);
  std::copy_n(genes.data(), genes.size(), matrix.data());
  return matrix;
}

py::array_t<double> genomes_to_array(const GenomeMatrix& genomes) {
  return doubles_to_array(genomes.data(),
                          {static_cast<py::ssize_t>(genomes.rows()), static_cast<py::ssize_t>(genomes.genome_size())});
}

py::dict evaluations_to_arrays(const Evaluations& outcomes, const std::vector<std::string>& state_columns) {
  const auto n = static_cast<py::ssize_t>(outcomes.size());
  py::dict arrays;
  arrays["bd"] = doubles_to_array(outcomes.bd.data(), {n, static_cast<py::ssize_t>(outcomes.bd_dims)});
  arrays["reward"] = doubles_to_array(outcomes.reward.data(), {n});
  arrays["area"] = wholes_to_array(outcomes.area);
  py::dict final_state;
  for (std::size_t c = 0; c < state_columns.size(); ++c) {
    py::array_t<double> column(n);
    for (py::ssize_t i = 0; i < n; ++i) column.mutable_data()[i] = outcomes.final_state[i * outcomes.state_columns + c];
    final_state[py::str(state_columns[c])] = column;
  }
  arrays["extra"] = final_state;  // Evaluations.extra, the Python name
  return arrays;
}

Evaluations evaluations_from_arrays(const py::handle& bd, const py::handle& reward, const py::handle& area,
                                    const ProblemInfo& problem) {
  const RowMajorDoubles bds = real_array(bd, "bd", 2);
  if (static_cast<std::size_t>(bds.shape(1)) != problem.bd_dims())
    throw py::value_error("bd must have " + std::to_string(problem.bd_dims()) + " columns, the problem's BD dimensions (got shape " +
                          shape_text(bds) + ")");
  const RowMajorDoubles rewards = real_array(reward, "reward", 1);
  const py::array areas = numpy_array(area, "area", 1, "iu", "whole numbers (an integer dtype)");
  const py::ssize_t n = bds.shape(0);
  if (rewards.shape(0) != n || areas.shape(0) != n)
    throw py::value_error("bd, reward and area must have one row per genome (got " + std::to_string(n) + ", " +
                          std::to_string(rewards.shape(0)) + " and " + std::to_string(areas.shape(0)) + ")");
  check_finite(bds, "bd", problem.bd_dims());
  check_finite(rewards, "reward", 1);
  constexpr int kRowMajor = py::array::c_style | py::array::forcecast;
  const auto area_values = py::array_t<std::int64_t, kRowMajor>::ensure(areas);
  // An unsigned area past int64 (2^64 - 1) would wrap to -1: it is read unsigned.
  const bool is_unsigned = areas.dtype().kind() == 'u';
  const auto unsigned_values = is_unsigned ? py::array_t<std::uint64_t, kRowMajor>::ensure(areas)
                                           : py::array_t<std::uint64_t, kRowMajor>();
  Evaluations outcomes;
  outcomes.bd_dims = problem.bd_dims();
  outcomes.resize(static_cast<std::size_t>(n), 0);
  for (py::ssize_t i = 0; i < n; ++i) {
    const std::int64_t a = area_values.data()[i];
    const bool outside = is_unsigned ? unsigned_values.data()[i] >= static_cast<std::uint64_t>(problem.reward_areas)
                                     : a < -1 || a >= problem.reward_areas;
    if (outside)
      throw py::value_error("area must be -1 (none) or an area in 0.." + std::to_string(problem.reward_areas - 1) +
                            " (row " + std::to_string(i) + " holds " +
                            (is_unsigned ? std::to_string(unsigned_values.data()[i]) : std::to_string(a)) + ")");
    outcomes.area[i] = static_cast<int>(a);
    const double r = rewards.data()[i];
    if (!is_possible_reward(r, outcomes.area[i]))
      throw py::value_error("reward must be in [0, 1], and 0 where area is -1 (row " + std::to_string(i) + " holds " +
                            format_exact(r) + " in area " + std::to_string(a) + ")");
  }
  std::copy_n(bds.data(), bds.size(), outcomes.bd.data());
  std::copy_n(rewards.data(), rewards.size(), outcomes.reward.data());
  return outcomes;
}

py::dict policies_to_arrays(const PolicySet& policies) {
  py::dict arrays = evaluations_to_arrays(policies.outcomes, {});
  arrays.attr("pop")("extra");
  arrays["genomes"] = genomes_to_array(policies.genomes);
  arrays["evaluation"] = wholes_to_array(policies.evaluation);
  return arrays;
}

}  // namespace serene
