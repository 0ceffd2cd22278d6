import { demoPath, demos } from '../../demos/demos.js';

/** Fills the gallery page with one card per demo, in list order. */
export function renderGallery(list = document.querySelector('.cards')) {
  for (const demo of demos) {
    const item = document.createElement('li');
    item.className = 'card';
    const link = document.createElement('a');
    link.href = demoPath(demo.slug);
    const thumb = document.createElement('img');
    thumb.src = `thumbs/${demo.slug}.png`;
    thumb.alt = `${demo.title} (still frame)`;
    thumb.loading = 'lazy';
    thumb.width = 320;
    thumb.height = 180;
    const title = document.createElement('h2');
    title.textContent = demo.title;
    const text = document.createElement('p');
    text.textContent = demo.description;
    link.append(thumb, title, text);
    item.append(link);
    list.append(item);
  }
}
