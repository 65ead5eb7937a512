// What the page keeps between visits, in localStorage (issue 12): one JSON value per key.
// When the browser blocks storage (private modes, a sandboxed frame: reading localStorage or
// setItem throws a SecurityError) or it is full (QuotaExceededError), the value is kept in
// memory for this visit and `problem` says why ('blocked' | 'full'); nothing else changes.
// The keys, all here so that "Reset" forgets every one of them:
export const SAVED_KEYS = {
  lessons: 'bcs-lessons-v1',  // lesson progress (public/js/lessons/progress_store.js)
  scene: 'bcs-scene-v1',      // the explorer's scene (public/js/autosave.js)
};

export function openStorage() {
  try {
    const s = window.localStorage;
    s.getItem(SAVED_KEYS.scene);  // throws where storage is blocked
    return s;
  } catch {
    return null;
  }
}

// `storage`: a Storage, or null (blocked). Returns {problem, read(), write(value), clear()}.
export function savedValue(key, storage = openStorage()) {
  let problem = storage ? null : 'blocked';
  let memory;  // the value written this visit (what read() gives when it could not be stored)
  return {
    get problem() { return problem; },
    read() {
      if (memory !== undefined) return memory;
      try {
        const text = storage?.getItem(key);
        return text ? JSON.parse(text) : null;
      } catch {
        return null;  // damaged: start again rather than fail
      }
    },
    write(value) {
      memory = value;
      if (!storage || problem === 'blocked') return;
      try {
        storage.setItem(key, JSON.stringify(value));
        problem = null;
      } catch (e) {
        problem = e?.name === 'SecurityError' ? 'blocked' : 'full';
      }
    },
    clear() {
      memory = undefined;
      try { storage?.removeItem(key); } catch { /* blocked: nothing was stored */ }
    },
  };
}

// "Reset": forgets every saved value (the scene and the lesson progress).
export function forgetSaved(storage = openStorage()) {
  for (const key of Object.values(SAVED_KEYS)) {
    try { storage?.removeItem(key); } catch { /* blocked: nothing was stored */ }
  }
}
