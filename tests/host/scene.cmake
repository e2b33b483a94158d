# Scene loading: JSON parsing, defaults, --set overrides and one case per class of bad input
# (tests/data/scenes/bad/cases.tsv lists the bad scenes and the message each must produce).
hfr_add_c_test(test_scene host hfr_io host/test_scene.c)
