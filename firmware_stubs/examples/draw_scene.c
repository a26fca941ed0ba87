/* draw_scene.c: the example firmware. Per frame: load the world, view,
 * projection and screen matrices, set clip volume, colour and background,
 * start the frame, stream every edge as a line-list line (two vertices
 * {x, y, z, 1}), end the frame and wait for it to be drawn. A scene of 2D
 * lines only is drawn in 2D mode (CONTROL.MODE_2D): no matrices, each line
 * two vertices {x, y, 0, 1} in pixels. */
#include "draw_scene.h"

#include "xparameters.h"

int draw_scene_check(const struct gfx3d_scene_image* scene) {
  uint32_t i;
  if (scene == NULL) return GFX3D_E_INVALID;
  if (scene->frame_count > 0U && scene->frames == NULL) return GFX3D_E_INVALID;
  if (scene->vertex_count > 0U && scene->positions == NULL) return GFX3D_E_INVALID;
  if (scene->edge_count > 0U && scene->edges == NULL) return GFX3D_E_INVALID;
  if (scene->line2d_count > 0U && scene->lines_2d == NULL) return GFX3D_E_INVALID;
  /* 3D edges and 2D lines in one frame need a mode change inside the frame. */
  if (scene->line2d_count > 0U && scene->edge_count > 0U) return GFX3D_E_INVALID;
  for (i = 0; i < 2U * scene->edge_count; ++i) {
    if (scene->edges[i] >= scene->vertex_count) return GFX3D_E_INVALID;
  }
  for (i = 0; i < scene->frame_count; ++i) {
    if (scene->frames[i].clip_volume >= GFX3D_CLIP_VOLUME_COUNT) return GFX3D_E_INVALID;
  }
  return GFX3D_OK;
}

static void draw_frame_2d(gfx3d_dev* dev, const struct gfx3d_scene_image* scene,
                          const struct gfx3d_frame_params* frame) {
  uint32_t l;
  gfx3d_set_mode(dev, GFX3D_CONTROL_MODE_2D); /* line list, no normalisation */
  gfx3d_set_color(dev, frame->color_2d);
  gfx3d_set_background(dev, frame->background);
  gfx3d_frame_start(dev);
  for (l = 0; l < scene->line2d_count; ++l) {
    const float* p = &scene->lines_2d[4U * l];
    gfx3d_vertex(dev, p[0], p[1], 0.0f, 1.0f);
    gfx3d_vertex(dev, p[2], p[3], 0.0f, 1.0f);
  }
  gfx3d_frame_end(dev);
}

static void draw_frame(gfx3d_dev* dev, const struct gfx3d_scene_image* scene,
                       const struct gfx3d_frame_params* frame) {
  uint32_t e;
  if (scene->edge_count == 0U && scene->line2d_count > 0U) {
    draw_frame_2d(dev, scene, frame);
    return;
  }
  gfx3d_load_matrix(dev, GFX3D_MATRIX_WORLD, frame->world);
  gfx3d_load_matrix(dev, GFX3D_MATRIX_VIEW, frame->view);
  gfx3d_load_matrix(dev, GFX3D_MATRIX_PROJECTION, frame->projection);
  gfx3d_load_matrix(dev, GFX3D_MATRIX_SCREEN, frame->screen);
  gfx3d_set_clip_volume(dev, frame->clip_volume, frame->clip_zmin);
  gfx3d_set_color(dev, frame->color);
  gfx3d_set_background(dev, frame->background);
  gfx3d_frame_start(dev);
  for (e = 0; e < scene->edge_count; ++e) {
    const float* a = &scene->positions[3U * scene->edges[2U * e]];
    const float* b = &scene->positions[3U * scene->edges[2U * e + 1U]];
    gfx3d_line(dev, a, b);
  }
  gfx3d_frame_end(dev);
}

int draw_scene(const struct gfx3d_scene_image* scene, UINTPTR base, enum gfx3d_wait_mode wait) {
  gfx3d_dev dev;
  uint32_t f;
  int rc = draw_scene_check(scene);
  if (rc != GFX3D_OK) return rc;
  rc = gfx3d_init(&dev, base);
  if (rc != GFX3D_OK) return rc;
  gfx3d_set_mode(&dev, scene->normalize & GFX3D_CONTROL_NORM_MASK); /* 3D, line list */
  for (f = 0; f < scene->frame_count; ++f) {
    draw_frame(&dev, scene, &scene->frames[f]);
    rc = gfx3d_wait_frame_done(&dev, wait);
    if (rc != GFX3D_OK) return rc;
  }
  return GFX3D_OK;
}

int draw_scene_main(const struct gfx3d_scene_image* scene) {
  return draw_scene(scene, (UINTPTR)XPAR_GFX3D_0_BASEADDR, GFX3D_WAIT_IRQ);
}
