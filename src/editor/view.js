/** The CodeMirror view of the editor: GLSL highlighting, the lint gutter, its keys, a dark look. */
import { basicSetup } from 'codemirror';
import { HighlightStyle, syntaxHighlighting } from '@codemirror/language';
import { lintGutter } from '@codemirror/lint';
import { EditorState } from '@codemirror/state';
import { EditorView, keymap } from '@codemirror/view';
import { tags } from '@lezer/highlight';
import { glsl } from './glslLanguage.js';

const highlightStyle = HighlightStyle.define([
  { tag: tags.keyword, color: '#c792ea' },
  { tag: tags.typeName, color: '#82aaff' },
  { tag: [tags.standard(tags.variableName), tags.atom], color: '#7fdbca' },
  { tag: tags.number, color: '#f78c6c' },
  { tag: tags.meta, color: '#ffcb6b' },
  { tag: tags.comment, color: '#7a8599', fontStyle: 'italic' },
  { tag: tags.string, color: '#c3e88d' },
  { tag: tags.operator, color: '#89ddff' },
]);

const darkTheme = EditorView.theme(
  {
    '&': { height: '100%', color: '#e0e0e0', backgroundColor: '#151515' },
    '.cm-content': { caretColor: '#fff', fontFamily: 'ui-monospace, SFMono-Regular, Menlo, Consolas, monospace' },
    '.cm-gutters': { backgroundColor: '#1b1b1b', color: '#6b6b6b', border: 'none' },
    '.cm-activeLine': { backgroundColor: 'rgb(255 255 255 / 0.04)' },
    '.cm-activeLineGutter': { backgroundColor: 'rgb(255 255 255 / 0.06)' },
    '&.cm-focused .cm-selectionBackground, .cm-selectionBackground, ::selection': { backgroundColor: '#264f78' },
    '&.cm-focused .cm-cursor': { borderLeftColor: '#fff' },
    '.cm-tooltip': { backgroundColor: '#222', border: '1px solid #444' },
  },
  { dark: true },
);

/** A view on `doc` in `parent`: onChange after each edit, onCompile on Mod-Enter, onSave on Mod-s. */
export function createView(parent, doc, { onChange, onCompile, onSave }) {
  const keys = keymap.of([
    { key: 'Mod-Enter', run: () => (onCompile(), true) },
    { key: 'Mod-s', run: () => (onSave(), true), preventDefault: true },
  ]);
  const changes = EditorView.updateListener.of((update) => update.docChanged && onChange());
  const extensions = [basicSetup, glsl, lintGutter(), syntaxHighlighting(highlightStyle), darkTheme, keys, changes];
  return new EditorView({ parent, state: EditorState.create({ doc, extensions }) });
}
