# Image I/O: PNG through OpenImageIO, multi-channel EXR through OpenEXRCore.
hfr_add_c_test(test_image_io host hfr_io host/test_image_io.c)
# The same through hfr's image helper process (hfr-image), as hfr itself does it.
hfr_add_c_test(test_image_client host hfr_image_client host/test_image_client.c)
set_property(TEST test_image_client APPEND PROPERTY ENVIRONMENT "HFR_IMAGE_HELPER=$<TARGET_FILE:hfr-image>")
add_dependencies(test_image_client hfr-image)
