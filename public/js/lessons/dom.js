// Small DOM helpers for the lesson page: elements from attributes and children, lesson HTML
// through DOMPurify, copying text, downloading a file.
import { DOMPurify } from '../../vendor/lesson_libs.js';

// el('button', {type: 'button', onclick: fn, class: 'x'}, 'text', child, ...)
export function el(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === null || v === false) continue;
    if (k.startsWith('on')) node.addEventListener(k.slice(2), v);
    else if (k === 'class') node.className = v;
    else if (k === 'html') {
      node.innerHTML = sanitise(v);
      applyMovedStyles(node);
      // A wide equation scrolls sideways on a narrow screen: it must be reachable by keyboard.
      node.querySelectorAll('.katex-display').forEach((m) => { m.tabIndex = 0; });
    }
    else if (k in node && typeof v !== 'string') node[k] = v;
    else node.setAttribute(k, v === true ? '' : String(v));
  }
  for (const c of children.flat()) if (c !== null && c !== undefined && c !== false) node.append(c);
  return node;
}

// The pages run under a strict Content-Security-Policy (index.html: no inline styles), which
// refuses the style attributes of KaTeX's HTML wherever they are parsed (DOMPurify's own
// document too). So each moves to a data attribute before parsing, and applyMovedStyles sets
// it through the CSSOM, which the policy allows. Lesson HTML comes from markdown-it, which
// writes a quote in text as &quot;: ` style="` occurs only inside a tag.
const MOVED_STYLE = 'data-bcs-style';
const moveStyles = (html) => html.replace(/ style="([^"]*)"/g, ` ${MOVED_STYLE}="$1"`);

export function applyMovedStyles(root) {
  for (const n of root.querySelectorAll(`[${MOVED_STYLE}]`)) {
    n.style.cssText = n.getAttribute(MOVED_STYLE);
    n.removeAttribute(MOVED_STYLE);
  }
}

export function sanitise(html) {
  return DOMPurify.sanitize(moveStyles(String(html ?? '')), { ADD_ATTR: ['aria-hidden'] });
}

export async function copyText(text) {
  try {
    await navigator.clipboard.writeText(text);
    return true;
  } catch {
    return false;
  }
}

export function download(name, text, type = 'application/json') {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = el('a', { href: url, download: name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}
