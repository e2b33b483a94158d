# hfr report's reader, summary, base64 and escaping (tests/data/results/ is the fixture).
hfr_add_c_test(test_report host hfr_core host/test_report.c)
# The whole-command tests of hfr report and of bench/accuracy/plot.py live in tests/cli/ and are
# registered here, beside the report's other tests (tests/cli/tests.cmake belongs to the CLI tier).
hfr_add_cli_test(cli_report cli_report.sh)
hfr_add_cli_test(cli_report_plot cli_report_plot.sh)
