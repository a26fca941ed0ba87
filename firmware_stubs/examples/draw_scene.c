/* SPDX-License-Identifier: Apache-2.0 */
/* draw_scene.c: the example firmware. Per frame: load the first object's
 * world matrix, the view, projection and screen matrices, set clip volume,
 * colour and background, start the frame, stream the object's edges (line
 * list: two vertices {x, y, z, 1} an edge; line strip: its strips, a
 * STRIP_RESTART before each but the frame's first); for every further
 * object wait for the pipeline to drain, load its world matrix and colour,
 * stream it; then the 2D lines, if any, in 2D mode (CONTROL.MODE_2D, set
 * once drained): two vertices {x, y, 0, 1} in pixels a line; end the frame
 * and wait for it to be drawn. A scene of 2D lines only needs no matrices. */
#include "draw_scene.h"

#include "xparameters.h"

/* The scene's object o (the legacy single object when object_count = 0),
 * copied field by field (a freestanding build has no memcpy for a struct
 * copy). */
static void object_at(const struct gfx3d_scene_image* scene, uint32_t o, struct gfx3d_object* out) {
  if (scene->object_count > 0U) {
    const struct gfx3d_object* ob = &scene->objects[o];
    out->vertex_count = ob->vertex_count;
    out->edge_count = ob->edge_count;
    out->positions = ob->positions;
    out->edges = ob->edges;
    out->strip_count = ob->strip_count;
    out->strip_starts = ob->strip_starts;
    out->strip_indices = ob->strip_indices;
    return;
  }
  out->vertex_count = scene->vertex_count;
  out->edge_count = scene->edge_count;
  out->positions = scene->positions;
  out->edges = scene->edges;
  out->strip_count = 0U;
  out->strip_starts = NULL;
  out->strip_indices = NULL;
}

static uint32_t object_count(const struct gfx3d_scene_image* scene) {
  return scene->object_count > 0U ? scene->object_count : 1U;
}

/* Some object has an edge (else the scene is 2D lines only). */
static int has_3d(const struct gfx3d_scene_image* scene) {
  uint32_t o;
  for (o = 0; o < object_count(scene); ++o) {
    struct gfx3d_object ob;
    object_at(scene, o, &ob);
    if (ob.edge_count > 0U) return 1;
  }
  return 0;
}

static int check_object(const struct gfx3d_object* ob, int strips) {
  uint32_t i;
  if (ob->vertex_count > 0U && ob->positions == NULL) return GFX3D_E_INVALID;
  if (ob->edge_count > 0U && ob->edges == NULL) return GFX3D_E_INVALID;
  for (i = 0; i < 2U * ob->edge_count; ++i) {
    if (ob->edges[i] >= ob->vertex_count) return GFX3D_E_INVALID;
  }
  if (!strips) return GFX3D_OK;
  if (ob->strip_count > 0U && (ob->strip_starts == NULL || ob->strip_indices == NULL)) return GFX3D_E_INVALID;
  for (i = 0; i < ob->strip_count; ++i) {
    uint32_t k;
    if (ob->strip_starts[i + 1U] < ob->strip_starts[i]) return GFX3D_E_INVALID;
    for (k = ob->strip_starts[i]; k < ob->strip_starts[i + 1U]; ++k) {
      if (ob->strip_indices[k] >= ob->vertex_count) return GFX3D_E_INVALID;
    }
  }
  return GFX3D_OK;
}

int draw_scene_check(const struct gfx3d_scene_image* scene) {
  uint32_t i;
  if (scene == NULL) return GFX3D_E_INVALID;
  if (scene->frame_count > 0U && scene->frames == NULL) return GFX3D_E_INVALID;
  if (scene->object_count > 0U && scene->objects == NULL) return GFX3D_E_INVALID;
  if (scene->line2d_count > 0U && scene->lines_2d == NULL) return GFX3D_E_INVALID;
  for (i = 0; i < object_count(scene); ++i) {
    struct gfx3d_object ob;
    object_at(scene, i, &ob);
    if (check_object(&ob, scene->line_strip != 0U) != GFX3D_OK) return GFX3D_E_INVALID;
  }
  for (i = 0; i < scene->frame_count; ++i) {
    if (scene->frames[i].clip_volume >= GFX3D_CLIP_VOLUME_COUNT) return GFX3D_E_INVALID;
    if (scene->object_count > 0U && scene->frames[i].objects == NULL) return GFX3D_E_INVALID;
  }
  return GFX3D_OK;
}

/* The 3D mode of the scene: its normalisation and primitive. */
static u32 mode_3d(const struct gfx3d_scene_image* scene) {
  return (scene->normalize & GFX3D_CONTROL_NORM_MASK) | (scene->line_strip != 0U ? GFX3D_CONTROL_LINE_STRIP : 0U);
}

/* Streams the 2D lines (the mode is MODE_2D, line list). */
static void stream_lines_2d(gfx3d_dev* dev, const struct gfx3d_scene_image* scene) {
  uint32_t l;
  for (l = 0; l < scene->line2d_count; ++l) {
    const float* p = &scene->lines_2d[4U * l];
    gfx3d_vertex(dev, p[0], p[1], 0.0f, 1.0f);
    gfx3d_vertex(dev, p[2], p[3], 0.0f, 1.0f);
  }
}

static void draw_frame_2d(gfx3d_dev* dev, const struct gfx3d_scene_image* scene,
                          const struct gfx3d_frame_params* frame) {
  gfx3d_set_mode(dev, GFX3D_CONTROL_MODE_2D); /* line list, no normalisation */
  gfx3d_set_color(dev, frame->color_2d);
  gfx3d_set_background(dev, frame->background);
  gfx3d_frame_start(dev);
  stream_lines_2d(dev, scene);
  gfx3d_frame_end(dev);
}

/* Streams one object; *first_strip is 1 until the frame's first strip. */
static void stream_object(gfx3d_dev* dev, const struct gfx3d_scene_image* scene, const struct gfx3d_object* ob,
                          int* first_strip) {
  uint32_t e;
  if (scene->line_strip == 0U) {
    for (e = 0; e < ob->edge_count; ++e) {
      const float* a = &ob->positions[3U * ob->edges[2U * e]];
      const float* b = &ob->positions[3U * ob->edges[2U * e + 1U]];
      gfx3d_line(dev, a, b);
    }
    return;
  }
  for (e = 0; e < ob->strip_count; ++e) {
    uint32_t k;
    if (!*first_strip) gfx3d_strip_restart(dev);
    *first_strip = 0;
    for (k = ob->strip_starts[e]; k < ob->strip_starts[e + 1U]; ++k) {
      const float* p = &ob->positions[3U * ob->strip_indices[k]];
      gfx3d_vertex(dev, p[0], p[1], p[2], 1.0f);
    }
  }
}

static void draw_frame(gfx3d_dev* dev, const struct gfx3d_scene_image* scene,
                       const struct gfx3d_frame_params* frame) {
  uint32_t o;
  int first_strip = 1;
  const int many = scene->object_count > 0U;
  struct gfx3d_object ob;
  if (!has_3d(scene) && scene->line2d_count > 0U) {
    draw_frame_2d(dev, scene, frame);
    return;
  }
  object_at(scene, 0U, &ob);
  gfx3d_load_matrix(dev, GFX3D_MATRIX_WORLD, many ? frame->objects[0].world : frame->world);
  gfx3d_load_matrix(dev, GFX3D_MATRIX_VIEW, frame->view);
  gfx3d_load_matrix(dev, GFX3D_MATRIX_PROJECTION, frame->projection);
  gfx3d_load_matrix(dev, GFX3D_MATRIX_SCREEN, frame->screen);
  gfx3d_set_clip_volume(dev, frame->clip_volume, frame->clip_zmin);
  gfx3d_set_color(dev, many ? frame->objects[0].color : frame->color);
  gfx3d_set_background(dev, frame->background);
  if (scene->line2d_count > 0U) gfx3d_set_mode(dev, mode_3d(scene)); /* the last frame ended in 2D mode */
  gfx3d_frame_start(dev);
  stream_object(dev, scene, &ob, &first_strip);
  for (o = 1U; o < object_count(scene); ++o) {
    /* No in-band state: drain, then the next object's world matrix. */
    gfx3d_wait_idle(dev);
    gfx3d_load_matrix(dev, GFX3D_MATRIX_WORLD, frame->objects[o].world);
    gfx3d_set_color(dev, frame->objects[o].color);
    object_at(scene, o, &ob);
    stream_object(dev, scene, &ob, &first_strip);
  }
  if (scene->line2d_count > 0U) {
    /* 2D lines after the 3D objects: drain, then switch the mode. */
    gfx3d_wait_idle(dev);
    gfx3d_set_mode(dev, GFX3D_CONTROL_MODE_2D);
    gfx3d_set_color(dev, frame->color_2d);
    stream_lines_2d(dev, scene);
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
  gfx3d_set_mode(&dev, mode_3d(scene)); /* 3D */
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

int draw_scene_firmware(void) {
  const struct gfx3d_scene_image* scene = gfx3d_scene();
  if (scene == NULL) return GFX3D_E_INVALID;
  return draw_scene_main(scene);
}
