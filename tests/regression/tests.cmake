# Tests of the regression concern.

# The golden-file comparison tool: its library directly, and the binary.
hocbf_add_test(test_csv_compare regression/test_csv_compare.cpp)
target_link_libraries(test_csv_compare PRIVATE hocbf_csv_compare)
target_compile_definitions(test_csv_compare PRIVATE
  HOCBF_CSV_COMPARE="$<TARGET_FILE:hocbf-csv-compare>")
add_dependencies(test_csv_compare hocbf-csv-compare)

# The plot scripts on tiny fixtures (skipped without a matplotlib interpreter).
hocbf_add_test(test_plot_scripts regression/test_plot_scripts.cpp)

# The paper's claims on configs/paper/.
hocbf_add_test(test_paper_claims regression/test_paper_claims.cpp)

# Golden CSVs of the paper runs; `tests/regression/golden.sh regenerate` rewrites them.
# The benchmark scenarios' (configs/benchmarks/) have their own,
# `golden.sh regenerate-bench`; the baseline filters' (docs/baselines.md),
# `golden.sh regenerate-baselines`; bench_unicycle is Fig. 2 and checks golden/fig2.csv.
foreach(golden_case fig1 fig2 fig3 fig4a fig5 filter_hocbf filter_homrcbf
        bench_acc bench_acc_gap_bias bench_double_integrator bench_double_integrator_bias
        bench_dubins_car bench_dubins_car_bias bench_unicycle
        filter_inflated filter_issf filter_tissf filter_rcbf filter_trcbf
        estimation_ekf estimation_ukf)
  add_test(NAME golden.${golden_case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regression/golden.sh check ${golden_case})
  set_tests_properties(golden.${golden_case} PROPERTIES
    ENVIRONMENT "HOCBF_BIN=$<TARGET_FILE_DIR:hocbf-sim>" TIMEOUT 300)
endforeach()

# The MPC solver's change (issue 11): each MPC case run with box_ddp (the default)
# and with LD_SLSQP, each checked against its golden (golden/ and golden/nlopt_slsqp/),
# the largest differences between the two printed; fails when min_distance moved by
# more than 0.01 m or a collision appeared or vanished.
foreach(solver_case fig1 fig2 fig3 bench_double_integrator bench_double_integrator_bias)
  add_test(NAME golden.solver_change.${solver_case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regression/golden.sh solver-change ${solver_case})
  set_tests_properties(golden.solver_change.${solver_case} PROPERTIES
    ENVIRONMENT "HOCBF_BIN=$<TARGET_FILE_DIR:hocbf-sim>" TIMEOUT 300)
endforeach()

# The closed loop as a whole: safety with perfect sensing, MPC behaviour, input box.
hocbf_add_test(test_closed_loop regression/test_closed_loop.cpp)

# The docs' performance tables are the blocks `scripts/bench.sh --report`
# prints (docs/performance.md): every marked block is one the report prints
# and carries its header (date, commit, machine, load), and no table of
# timings is left outside one. Runs no benchmark; the standard library only.
add_test(NAME docs.bench_report
  COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/bench_report.py check)
add_test(NAME docs.bench_report_selftest
  COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/bench_report.py selftest)
