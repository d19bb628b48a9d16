#pragma once
// The one place where NumPy arrays meet the evaluation seam
// (engine/evaluation.hpp): genomes, problems, outcomes and policy sets to and
// from arrays, each checked, with a pybind11::value_error (ValueError) that
// says what is wrong. The Python surface has d-dimensional BDs (bd[n, d],
// d bounds); the seam has d = 2 today, and only this file knows it.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <utility>
#include <vector>

#include "algorithms/policy_set.hpp"
#include "engine/evaluation.hpp"

namespace serene {

namespace py = pybind11;

using BdBounds = std::vector<std::pair<double, double>>;

// A problem given from Python; ValueError for a BD dimension the seam lacks.
ProblemInfo problem_from_python(long genome_size, const BdBounds& bd_bounds, int reward_areas);
BdBounds bd_bounds_of(const ProblemInfo& problem);

// genomes: a 2-D array of reals with the problem's genome size per row, all finite.
GenomeMatrix genomes_from_array(const py::handle& genomes, std::size_t genome_size);
py::array_t<double> genomes_to_array(const GenomeMatrix& genomes);

// Outcomes as arrays: "bd" [n, d], "reward" [n], "area" [n] (int64, -1 for
// none) and, in "extra" (Evaluations.extra), each named final-state column [n].
py::dict evaluations_to_arrays(const Evaluations& outcomes, const std::vector<std::string>& state_columns);
// Outcomes of `rows` genomes from Python arrays: bd [rows, d] and reward
// [rows] finite, area [rows] whole numbers in -1..reward_areas-1.
Evaluations evaluations_from_arrays(const py::handle& bd, const py::handle& reward, const py::handle& area,
                                    const ProblemInfo& problem);
// A policy set's "genomes", "bd", "reward", "area" and "evaluation" arrays.
py::dict policies_to_arrays(const PolicySet& policies);

}  // namespace serene
