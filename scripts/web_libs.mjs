// The npm libraries the page uses, as one module: scripts/build_web.mjs bundles this file
// with esbuild into public/vendor/lesson_libs.js, so the site needs no CDN and no import map.
export { default as MarkdownIt } from 'markdown-it';
export { default as markdownItFrontMatter } from 'markdown-it-front-matter';
export { default as markdownItKatex } from '@vscode/markdown-it-katex';
export { parseDocument, LineCounter } from 'yaml';
export { default as jsep } from 'jsep';
export { default as DOMPurify } from 'dompurify';
