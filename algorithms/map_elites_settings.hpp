#pragma once
// Parameters of MAP-Elites and CMA-ME (docs/spec.md §4, the paper's appendix); the
// mutation sigma of ME is AlgorithmSettings::sigma, shared with NS. Both
// archive their elites in the same kind of grid.
namespace serene {

// How the archive divides the BD bounds into cells (archive_grid.hpp).
enum class GridKind {
  regular,  // the paper's: the same number of cells along every axis
  cvt,      // a centroidal Voronoi tessellation (Vassiliades et al. 2018)
};

// The default number of CVT cells: as many as the paper's 50 x 50 grid.
constexpr int kDefaultCentroids = 2500;

struct MapElitesSettings {
  int initial = 100;  // random genomes that seed the grid (CMA-ME too)
  int batch = 100;    // children per batch
  GridKind grid = GridKind::regular;
  int cells = 0;      // regular: cells per axis; 0: from the BD's dimensions (50 in 2-D)
  int centroids = kDefaultCentroids;  // cvt: its cells
};

// How an optimizing emitter ranks its samples for CMA-ES and when it restarts
// at a random elite (docs/spec.md §4).
enum class CmaMeRanking {
  fontaine,       // Fontaine et al.: by reward alone; on CMA-ES's stops, flat fitness included
  released,       // the released code: by reward alone; when none of its samples would
                  // have been stored alone, a tie with the incumbent counting as stored
  entered_first,  // as improvement emitters: samples that entered the grid (ties do not)
                  // first, then by reward; when none entered, or on CMA-ES's stops
};

struct CmaMeSettings {
  int emitters = 15;
  int population = 37;  // lambda of each emitter's CMA-ES
  double sigma0 = 0.5;  // initial step size, at every (re)start
  CmaMeRanking ranking = CmaMeRanking::fontaine;
};

}  // namespace serene
