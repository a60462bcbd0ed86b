/* The C interface of the shadelab_oiio module (oiio_io.cpp), which image.cpp dlopens. */
#pragma once
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

enum {
  SHADELAB_OIIO_OK = 0,
  SHADELAB_OIIO_CANNOT_OPEN = 1,   /* err: why (unknown format, missing file...) */
  SHADELAB_OIIO_NO_PIXELS = 2,
  SHADELAB_OIIO_CANNOT_DECODE = 3,
  SHADELAB_OIIO_NO_WRITER = 4,     /* no writer for the final name's extension */
  SHADELAB_OIIO_CANNOT_WRITE = 5
};

/* Returns the caller's buffer for width x height x channels floats. */
typedef float* (*shadelab_oiio_alloc)(void* ctx, int width, int height, int channels);

/* Reads `path` into the buffer alloc returns: 8/16-bit integers become value / max. */
int shadelab_oiio_read(const char* path, void* ctx, shadelab_oiio_alloc alloc, char* err, size_t err_size);
typedef int (*shadelab_oiio_read_fn)(const char*, void*, shadelab_oiio_alloc, char*, size_t);

/* Writes float `pixels` (EXR, HDR) or, when pixels is NULL, 8-bit `bytes` to `temp_path`, in the
   format `final_path`'s extension names. */
int shadelab_oiio_write(const char* final_path, const char* temp_path, int width, int height, int channels,
                        const float* pixels, const unsigned char* bytes, char* err, size_t err_size);
typedef int (*shadelab_oiio_write_fn)(const char*, const char*, int, int, int, const float*, const unsigned char*,
                                      char*, size_t);

#ifdef __cplusplus
}
#endif
