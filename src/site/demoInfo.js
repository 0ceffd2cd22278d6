import { demos } from '../../demos/demos.js';

/** The demo list's entry for a demo page: its title and description. */
export const demoInfo = (name) => demos.find((d) => d.slug === name) ?? { title: name, description: '' };

/** The info panel in a demo page's corner: home link, title, description, and any extra links. */
export function infoPanel(info, ...extra) {
  const panel = document.createElement('header');
  panel.className = 'info';
  const home = document.createElement('a');
  home.href = '../../';
  home.textContent = 'raylab';
  const title = document.createElement('h1');
  title.append(home, ` / ${info.title}`);
  const text = document.createElement('p');
  text.textContent = info.description;
  panel.append(title, text);
  for (const item of extra.filter(Boolean)) {
    const line = document.createElement('p');
    line.append(item);
    panel.append(line);
  }
  return panel;
}
