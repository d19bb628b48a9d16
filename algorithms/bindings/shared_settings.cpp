#include "algorithms/bindings/algorithm_binding.hpp"
#include "algorithms/bindings/setting_kinds.hpp"

namespace serene {

const SettingsSchema<AlgorithmSettings>& shared_settings_schema() {
  using Shared = AlgorithmSettings;
  static const SettingsSchema<Shared> schema = {
      whole_setting<Shared>({"--pop-size", "", "population", "Population size M (RND: genomes per generation)", "M"},
                            member_of(&Shared::population), 1),
      whole_setting<Shared>({"--offspring-per-parent", "", "offspring_per_parent", "Offspring per parent m", "m"},
                            member_of(&Shared::offspring_per_parent), 1),
      positive_real_setting<Shared>(
          {"--sigma", "", "sigma", "Gaussian mutation sigma (the released code: 0.05, the paper's appendix: 0.5)",
           "σ"},
          member_of(&Shared::sigma)),
      whole_setting<Shared>({"--archive-additions", "", "archive_additions",
                             "Policies added to the novelty archive per generation N_Q", "N_Q"},
                            member_of(&Shared::archive_additions), 0),
      whole_setting<Shared>({"--novelty-k", "", "novelty_k", "Nearest neighbours k of the novelty", "k"},
                            member_of(&Shared::novelty_k), 1),
  };
  return schema;
}

}  // namespace serene
