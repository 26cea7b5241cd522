# Tests of comparisons/: coarse-graining, structure factors, clusters, classification
# (analysis, against exact references), and the compare/sweep commands end to end.
freecool_test(comparisons_analysis_test
  SOURCES coarse_grain_test.cpp structure_factor_test.cpp clusters_test.cpp
          classification_test.cpp linear_prediction_test.cpp
  LIBS freecool_comparisons freecool_stability)
freecool_test(comparisons_command_test
  SOURCES compare_command_test.cpp
  LIBS freecool_comparisons)
