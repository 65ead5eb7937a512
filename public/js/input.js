// Forwards the canvas's pointer, wheel and key events to the app
// (web/platform/input_router.h decides what goes to the camera and what to the ImGui panels).
// Pointer phases and kinds are the app's own enums (app.PointerPhase, app.PointerKind, bound
// from web/platform/input_router.h's name tables), so both sides share one definition.
// Keys are only seen while the canvas has focus (it takes focus when pressed), so the rest of
// the page keeps its keyboard. Tab and Shift+Tab are never the app's: they always move focus
// in and out of the canvas (no keyboard trap). Keys still held when the canvas loses focus are
// released in the app, whose key-up would otherwise go to another element and leave the app
// (and its ImGui panels) thinking they are down.
const BUTTON_TO_IMGUI = [0, 2, 1, 3, 4];  // DOM: left, middle, right -> ImGui: left, right, middle

// `onPointerUp(pointerType)` runs after each release reached the app (the soft keyboard's hook).
export function forwardInput(canvas, app, onPointerUp = () => {}) {
  const { PointerPhase: phase, PointerKind: kinds } = app;
  const at = (e) => {
    const r = canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  };
  const kind = (e) => kinds[e.pointerType] ?? kinds.mouse;
  const button = (e) => BUTTON_TO_IMGUI[e.button] ?? 0;

  canvas.addEventListener('pointerdown', (e) => {
    canvas.focus({ preventScroll: true });
    canvas.setPointerCapture(e.pointerId);
    app.pointer(phase.down, e.pointerId, kind(e), ...at(e), button(e), e.shiftKey);
    e.preventDefault();
  });
  canvas.addEventListener('pointermove', (e) => app.pointer(phase.move, e.pointerId, kind(e), ...at(e), e.buttons, e.shiftKey));
  canvas.addEventListener('pointerup', (e) => {
    app.pointer(phase.up, e.pointerId, kind(e), ...at(e), button(e), e.shiftKey);
    onPointerUp(e.pointerType);
  });
  canvas.addEventListener('pointercancel', (e) => app.pointer(phase.cancel, e.pointerId, kind(e), ...at(e), 0, false));
  canvas.addEventListener('pointerleave', (e) => {
    if (e.pointerType === 'mouse') app.pointer(phase.leave, e.pointerId, kinds.mouse, ...at(e), 0, false);
  });
  canvas.addEventListener('contextmenu', (e) => e.preventDefault());  // right-drag pans
  canvas.addEventListener('wheel', (e) => {
    const scale = e.deltaMode === 1 ? 16 : e.deltaMode === 2 ? canvas.clientHeight : 1;
    app.wheel(...at(e), e.deltaY * scale);
    e.preventDefault();
  }, { passive: false });
  const held = new Set();
  const key = (down) => (e) => {
    if (e.key === 'Tab') return;
    if (down) held.add(e.key);
    else held.delete(e.key);
    const mods = (e.ctrlKey ? 1 : 0) | (e.shiftKey ? 2 : 0) | (e.altKey ? 4 : 0) | (e.metaKey ? 8 : 0);
    const codepoint = [...e.key].length === 1 ? e.key.codePointAt(0) : 0;
    if (app.key(e.key, down, mods, codepoint)) e.preventDefault();
  };
  canvas.addEventListener('keydown', key(true));
  canvas.addEventListener('keyup', key(false));
  canvas.addEventListener('blur', () => {
    for (const k of held) app.key(k, false, 0, 0);
    held.clear();
  });
}
