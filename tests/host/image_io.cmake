# Image I/O: PNG through OpenImageIO, multi-channel EXR through OpenEXRCore.
hfr_add_c_test(test_image_io host hfr_io host/test_image_io.c)
