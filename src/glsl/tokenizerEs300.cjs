/**
 * Stands in for `glsl-tokenizer/string` in the browser build (vite.config.js aliases it), so
 * that glslify-bundle reads GLSL ES 3.00 and keeps unsigned literals whole exactly as in the
 * Node build, which wraps the module in require.cache the same way (src/glsl/bundle.js).
 * CommonJS because glslify-bundle require()s it and calls the export.
 */
const { es300Tokenizer } = require('./core.js');

// The `.js` suffix keeps the alias (an exact match on `glsl-tokenizer/string`) from applying here.
module.exports = es300Tokenizer(require('glsl-tokenizer/string.js'));
