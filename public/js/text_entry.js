// The soft keyboard for the app's ImGui fields on touch devices. ImGui draws its fields in
// the canvas, which a phone does not type into; so while a field is being edited after a tap
// (the app's textEntry: "decimal" for a number, "text" otherwise) a real, invisible <input>
// with that inputmode has the focus. What is typed there goes to the field as characters
// (the input's value is diffed, so keyboards that compose words work too), Enter ends the
// edit, and so does leaving the input (blur: the value typed so far is entered).
export function attachTextEntry(canvas, app, call) {
  const input = document.createElement('input');
  input.type = 'text';
  input.className = 'bcs-text-entry';
  input.setAttribute('aria-label', 'value of the field being edited in the 3D view');
  input.autocomplete = 'off';
  input.setAttribute('autocorrect', 'off');
  input.setAttribute('autocapitalize', 'off');
  input.spellcheck = false;
  input.tabIndex = -1;  // reached by tapping a field, never by Tab (which moves in and out of the canvas)
  // Invisible but real: 16 px text (smaller makes iOS zoom the page), no size, no pointer.
  Object.assign(input.style, {
    position: 'fixed', left: '0px', top: '0px', width: '1px', height: '1px', opacity: '0', border: '0',
    padding: '0', fontSize: '16px', pointerEvents: 'none', zIndex: '-1',
  });
  canvas.insertAdjacentElement('afterend', input);

  let typed = '';      // the input's value as the field has it
  let quiet = false;   // blurring because the field's edit ended already
  const key = (name) => { app.key(name, true, 0, 0); app.key(name, false, 0, 0); };
  const close = () => {
    quiet = true;
    input.blur();
    quiet = false;
  };
  const editing = () => call('textEntry').mode;

  input.addEventListener('input', () => {
    const now = input.value;
    let same = 0;
    while (same < typed.length && same < now.length && typed[same] === now[same]) ++same;
    for (let i = same; i < typed.length; ++i) key('Backspace');
    if (now.length > same) app.typeText(now.slice(same));
    typed = now;
  });
  input.addEventListener('keydown', (e) => {
    if (e.key !== 'Enter' && e.key !== 'Escape') return;
    e.preventDefault();
    key(e.key);
    close();
  });
  input.addEventListener('blur', () => {
    if (!quiet && editing()) key('Enter');
  });

  // After each frame, and at once after a tap (inside its handler, where a phone allows the
  // keyboard to open): focus the input while a field is edited after a tap, else let it go.
  let touched = false;
  const sync = () => {
    const mode = editing();
    if (mode && touched && document.activeElement !== input) {
      input.inputMode = mode;
      input.value = typed = '';
      input.focus({ preventScroll: true });
    } else if (!mode && document.activeElement === input) {
      close();
    }
  };
  return {
    sync,
    remove: () => input.remove(),  // the app that owned it is gone (bridge.js, a restart)
    tapped: (pointerType) => {
      touched = pointerType === 'touch' || pointerType === 'pen';
      if (!touched) return;
      app.flushInput();
      sync();
    },
  };
}
