#!/usr/bin/env node
// The raylab command line (`raylab --help`): src/cli/main.js.
import { main } from '../src/cli/main.js';

process.exitCode = await main();
