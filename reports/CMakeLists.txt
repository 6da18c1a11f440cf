# Result files and test reports: the simulate/modes outputs, run.json, and the PDF report
# (PLplot's pdfcairo driver) with its CSV bundle. SHA-256 from OpenSSL's libcrypto.
find_package(OpenSSL REQUIRED)
add_library(forkbench_reports
  simulation_outputs.cpp
  sha256.cpp
  run_manifest.cpp
  pdf_plot.cpp
  pdf_axes.cpp
  report_inputs.cpp
  report_analysis.cpp
  report_series.cpp
  page_frame.cpp
  page_title.cpp
  page_time_histories.cpp
  page_spectra.cpp
  page_loads.cpp
  page_calibration.cpp
  page_calibration_records.cpp
  page_calibration_parameters.cpp
  page_diagnosis.cpp
  page_diagnosis_checks.cpp
  test_report.cpp
  load_case_inputs.cpp
  load_case_checks.cpp
  load_case_durability.cpp
  load_case_title_page.cpp
  load_case_history_pages.cpp
  load_case_durability_page.cpp
  load_case_report.cpp
  run_job.cpp
  sensitivity_report.cpp
)
target_include_directories(forkbench_reports PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forkbench_reports
  PUBLIC forkbench_diagnosis forkbench_calibration forkbench_measurement forkbench_bench forkbench_loads forkbench_common
  PRIVATE PkgConfig::PLPLOT OpenSSL::Crypto)
