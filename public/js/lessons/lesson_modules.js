// The lesson page's module graph (lesson_page.js and everything it imports), paths relative
// to the site's root. main.js asks for all of them at once in lesson mode, so the browser
// fetches them side by side while the wasm compiles, instead of one import level after
// another whenever the busy main thread gets round to parsing the level above.
// tests/lessons/lesson_format.test.mjs checks the list against the imports.
export const LESSON_MODULES = [
  'js/lessons/lesson_page.js', 'js/lessons/dom.js', 'vendor/lesson_libs.js', 'js/lessons/ui_strings.js',
  'js/lessons/lesson_catalogue.js', 'js/lessons/lesson_format.js', 'js/lessons/expressions.js',
  'js/lessons/step_scene.js', 'js/lessons/lesson_facts.js', 'js/lessons/progress_store.js',
  'js/lessons/lesson_runner.js', 'js/lessons/apply_scene.js', 'js/lessons/lesson_view.js',
  'js/lessons/lesson_controls.js', 'js/lessons/lesson_list.js', 'js/lessons/summary_view.js',
  'js/lessons/scene_description.js', 'js/lessons/embed_api.js', 'js/lessons/glossary.js', 'js/lessons/first_scene.js',
  'js/saved_state.js',
];
// Fetched by the catalogue first (lesson_catalogue.js).
export const LESSON_INDEX = 'lessons/index.yaml';
