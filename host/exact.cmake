# Sources of the exact intersector's host side: the max-mipmap pyramid builder.
target_sources(hfr_core PRIVATE height_pyramid.c)
