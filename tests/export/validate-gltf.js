#!/usr/bin/env node
// Runs the Khronos glTF validator (npm gltf-validator) on .gltf and .glb files and prints, for
// each, the counts of its report and every message. Exits 1 when any file has an error or a
// warning (infos and hints are printed, not failed on), 2 when it cannot run (no validator
// folder, a file that cannot be read).
// Usage: node validate-gltf.js --validator DIR FILE...
//   DIR: the folder gltf-validator is installed in (scripts/deps.sh: build/tools/gltf-validator),
//   holding node_modules/gltf-validator.
'use strict';

const fs = require('fs');
const path = require('path');

const kSeverity = ['error', 'warning', 'info', 'hint'];

function usage(message) {
  console.error(`validate-gltf: ${message}`);
  console.error('usage: node validate-gltf.js --validator DIR FILE...');
  process.exit(2);
}

function parseArguments(argv) {
  let validator = null;
  const files = [];
  for (let i = 0; i < argv.length; ++i) {
    if (argv[i] === '--validator') {
      if (i + 1 >= argv.length) usage('--validator needs a folder');
      validator = argv[++i];
    } else {
      files.push(argv[i]);
    }
  }
  if (validator === null) usage('--validator DIR is required');
  if (files.length === 0) usage('no file to validate');
  return {validator, files};
}

function loadValidator(dir) {
  const module = path.resolve(dir, 'node_modules', 'gltf-validator');
  if (!fs.existsSync(path.join(module, 'package.json'))) {
    console.error(`validate-gltf: the glTF validator is not installed in ${path.resolve(dir)}: ` +
                  'run scripts/deps.sh (it installs the npm package gltf-validator there)');
    process.exit(2);
  }
  return require(module);
}

// The report of one file: its counts, then one line per message.
async function validateFile(validator, file) {
  let bytes;
  try {
    bytes = new Uint8Array(fs.readFileSync(file));
  } catch (error) {
    console.error(`validate-gltf: cannot read ${file}: ${error.message}`);
    return {failed: true, unreadable: true};
  }
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0,  // every issue
    // Buffers and images beside a .gltf, relative to its folder.
    externalResourceFunction: (uri) => new Promise((resolve, reject) => {
      const resource = path.resolve(path.dirname(file), decodeURIComponent(uri));
      fs.readFile(resource, (error, data) => error ? reject(error.toString()) : resolve(new Uint8Array(data)));
    }),
  });
  const issues = report.issues;
  console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
              `${issues.numInfos} infos, ${issues.numHints} hints`);
  for (const m of issues.messages) {
    const where = m.pointer !== undefined ? ` at ${m.pointer}` : (m.offset !== undefined ? ` at byte ${m.offset}` : '');
    console.log(`  ${kSeverity[m.severity] || m.severity} ${m.code}${where}: ${m.message}`);
  }
  return {failed: issues.numErrors > 0 || issues.numWarnings > 0, unreadable: false};
}

async function main() {
  const {validator: dir, files} = parseArguments(process.argv.slice(2));
  const validator = loadValidator(dir);
  console.log(`gltf-validator ${validator.version()}`);
  let failed = false, unreadable = false;
  for (const file of files) {
    const result = await validateFile(validator, file);
    failed = failed || result.failed;
    unreadable = unreadable || result.unreadable;
  }
  process.exit(unreadable ? 2 : (failed ? 1 : 0));
}

main().catch((error) => {
  console.error(`validate-gltf: ${error && error.stack ? error.stack : error}`);
  process.exit(2);
});
