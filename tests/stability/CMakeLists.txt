# Tests of the mean-field cooling ODE, core/transport and the stability module (linear modes,
# critical restitution, transition lines, CVODE mode growth, the `freecool stability` command).
freecool_test(stability_mean_field_cooling_test SOURCES mean_field_cooling_test.cpp LIBS freecool_stability)
freecool_test(transport_test SOURCES transport_test.cpp LIBS freecool_core)
freecool_test(stability_linear_test SOURCES linear_test.cpp LIBS freecool_stability)
freecool_test(stability_lines_test SOURCES lines_test.cpp LIBS freecool_stability)
freecool_test(stability_growth_test SOURCES growth_test.cpp LIBS freecool_stability)
freecool_test(stability_command_test SOURCES stability_command_test.cpp LIBS freecool_core)
freecool_test(stability_linearisation_test SOURCES linearisation_test.cpp LIBS freecool_stability)
