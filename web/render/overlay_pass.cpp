#include "web/render/overlay_pass.h"

namespace bcs::web {

OverlayPass::OverlayPass()
    : program_("overlay.vert.glsl", "overlay.frag.glsl"), vao_(make_vertex_array()), vbo_(make_buffer()) {
  glBindVertexArray(vao_.id());
  glBindBuffer(GL_ARRAY_BUFFER, vbo_.id());
  const GLsizei stride = 8 * sizeof(float);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(3 * sizeof(float)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(7 * sizeof(float)));
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void OverlayPass::upload_and_draw(const std::vector<OverlayVertex>& v, GLenum mode, float pixel_ratio) {
  if (v.empty()) return;
  std::vector<float> data;
  data.reserve(v.size() * 8);
  for (const auto& o : v) {
    const glm::vec3 lin = linear_from_srgb(glm::vec3(o.colour));
    data.insert(data.end(), {o.position.x, o.position.y, o.position.z, lin.x, lin.y, lin.z, o.colour.w,
                             o.size * pixel_ratio});
  }
  glBindBuffer(GL_ARRAY_BUFFER, vbo_.id());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STREAM_DRAW);
  glBindVertexArray(vao_.id());
  glDrawArrays(mode, 0, static_cast<GLsizei>(v.size()));
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void OverlayPass::draw(const std::vector<OverlayBatch>& batches, const FrameView& view, float lift) {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  program_.use();
  program_.set("u_proj", view.proj);
  program_.set("u_lift", lift);
  for (const auto& b : batches) {
    program_.set("u_model_view", view.view * b.model);
    program_.set("u_points", 0);
    upload_and_draw(b.lines, GL_LINES, view.pixel_ratio);
    program_.set("u_points", 1);
    upload_and_draw(b.points, GL_POINTS, view.pixel_ratio);
  }
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
}

}  // namespace bcs::web
