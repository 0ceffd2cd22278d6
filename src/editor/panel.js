/** DOM helpers of the editor panel: text goes in as textContent, never as markup. */
export function element(tag, className, text) {
  const node = document.createElement(tag);
  node.className = className;
  if (text !== undefined) node.textContent = text;
  return node;
}

export function button(label, title, onClick) {
  const node = element('button', 'shader-editor-button', label);
  node.type = 'button';
  node.title = title;
  node.dataset.action = label.toLowerCase();
  node.addEventListener('click', onClick);
  return node;
}

/** Offers `text` as a download named `name`. */
export function saveText(text, name) {
  const url = URL.createObjectURL(new Blob([text], { type: 'text/plain' }));
  const anchor = document.createElement('a');
  anchor.href = url;
  anchor.download = name;
  anchor.hidden = true;
  document.body.append(anchor);
  anchor.click();
  anchor.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}
