# Image I/O: PNG through OpenImageIO, multi-channel EXR through OpenEXRCore.
hfr_add_c_test(test_image_io host hfr_io host/test_image_io.c)
hfr_add_c_test(test_tone_map host hfr_core host/test_tone_map.c)
