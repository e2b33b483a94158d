# Sources of the exact intersector's host side: the max-mipmap pyramid builder.
target_sources(hfr_core_base PRIVATE height_pyramid.c)
