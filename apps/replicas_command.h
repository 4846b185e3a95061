// floe replicas: the statistics a registered criterion over replica runs
// needs (docs/validation.md, "The width test's runs"). A random-packed
// sheet's maximum scatters by about ±7% from packing to packing, so a
// criterion judges means over packings, and whether two widths or models
// differ is a test against that scatter. This command takes groups of
// runs, given as the run directories (their ice_load_analysis.json) or as
// numbers in kN when the runs are gone and only their tables are left, and
// prints each group's mean, deviation, confidence interval and count in a
// band, Welch's t test of each group against the one before, and a one-way
// analysis of variance over all groups. Until it, these were computed by
// hand.
#pragma once

namespace floe::apps
{
  /// Usage text of floe replicas (also part of floe --help).
  extern const char *replicas_usage;

  /// floe replicas --group LABEL ITEM... [--group ...] [options]; argv[1] is
  /// "replicas". Parses its own options; returns the exit status (2 for bad
  /// input: the item and what to do).
  int replicas_command(int argc, char **argv);
} // namespace floe::apps
