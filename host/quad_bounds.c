#include "quad_bounds.h"

#include <limits.h>
#include <math.h>

/* Solves rel = z * (forward + right * sx + up * sy) for (z, z sx, z sy) by Cramer's rule in
 * double: any camera basis, orthogonal or not. 0 when the basis is degenerate. */
static int camera_coords(const HfrCameraParams *cam, const double rel[3], double out[3])
{
    const hfr_float4 *cols[3] = {&cam->forward, &cam->right, &cam->up};
    double m[3][3];
    for (int c = 0; c < 3; c++) {
        m[0][c] = cols[c]->x, m[1][c] = cols[c]->y, m[2][c] = cols[c]->z;
    }
    double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                 m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                 m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    if (fabs(det) < 1e-300)
        return 0;
    for (int c = 0; c < 3; c++) {
        double k[3][3];
        for (int r = 0; r < 3; r++)
            for (int j = 0; j < 3; j++)
                k[r][j] = j == c ? rel[r] : m[r][j];
        out[c] = (k[0][0] * (k[1][1] * k[2][2] - k[1][2] * k[2][1]) -
                  k[0][1] * (k[1][0] * k[2][2] - k[1][2] * k[2][0]) +
                  k[0][2] * (k[1][0] * k[2][1] - k[1][1] * k[2][0])) / det;
    }
    return 1;
}

static cl_int to_int(double v)
{
    return v < (double)INT_MIN / 2 ? INT_MIN / 2 : (v > (double)INT_MAX / 2 ? INT_MAX / 2 : (cl_int)v);
}

void hfr_quad_bounds(const HfrCameraParams *cam, const HfrSurfaceParams *surf, cl_int bounds[4])
{
    bounds[0] = bounds[2] = INT_MIN / 2, bounds[1] = bounds[3] = INT_MAX / 2;
    double x_min = INFINITY, x_max = -INFINITY, y_min = INFINITY, y_max = -INFINITY;
    for (int corner = 0; corner < 4; corner++) {
        double s = (corner & 1) ? 0.5 : -0.5, r = (corner & 2) ? 0.5 : -0.5;
        double rel[3] = {
            surf->center.x + s * surf->size_tiling.x * surf->tangent.x + r * surf->size_tiling.y * surf->bitangent.x - cam->position.x,
            surf->center.y + s * surf->size_tiling.x * surf->tangent.y + r * surf->size_tiling.y * surf->bitangent.y - cam->position.y,
            surf->center.z + s * surf->size_tiling.x * surf->tangent.z + r * surf->size_tiling.y * surf->bitangent.z - cam->position.z};
        double q[3];
        /* a corner at or behind the camera's plane: the projection is no convex quad */
        if (!camera_coords(cam, rel, q) || !(q[0] > 1e-6))
            return;
        double sx = q[1] / q[0], sy = q[2] / q[0];
        double x = (sx + 1.0) * 0.5 * cam->width - 0.5, y = (1.0 - sy) * 0.5 * cam->height - 0.5;
        x_min = fmin(x_min, x), x_max = fmax(x_max, x), y_min = fmin(y_min, y), y_max = fmax(y_max, y);
    }
    /* the pixels whose centres lie in the projected quad's box, and 2 more on each side */
    bounds[0] = to_int(floor(x_min) - 2.0), bounds[1] = to_int(ceil(x_max) + 2.0);
    bounds[2] = to_int(floor(y_min) - 2.0), bounds[3] = to_int(ceil(y_max) + 2.0);
}
