#pragma once
// Parameters of MAP-Elites and CMA-ME (docs/spec.md §4, the paper's appendix); the
// mutation sigma of ME is AlgorithmSettings::sigma, shared with NS.
namespace serene {

struct MapElitesSettings {
  int initial = 100;  // random genomes that seed the grid (CMA-ME too)
  int batch = 100;    // children per batch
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
