# Sources of `hfr report` (the accuracy study's offline HTML page from hfr compare's results).
target_sources(hfr_core_base PRIVATE cmd_report.c report_results.c report_text.c report_embed.c
               report_summary.c report_html.c)
