// Validates one .glb with third-party tools and prints one JSON line:
//   node validate.mjs FILE.glb
// - the Khronos glTF validator (gltf-validator): issue counts and messages;
// - glTF-Transform (@gltf-transform/core + extensions) with the draco3d
//   decoder: every mesh's primitives decoded, with their vertex and index counts.
// The C++ test (tests/gltf/test_gltf_validator.cpp) checks the numbers. This
// file is copied into the build folder beside node_modules (npm ci there), so
// that node resolves the packages from there.

import { readFile } from 'node:fs/promises';
import { basename } from 'node:path';

import { NodeIO } from '@gltf-transform/core';
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';
import draco3d from 'draco3d';
import validator from 'gltf-validator';

const MAX_REPORTED_ISSUES = 100;

async function khronosReport(bytes, name) {
    const report = await validator.validateBytes(bytes, { uri: name, maxIssues: MAX_REPORTED_ISSUES });
    return {
        errors: report.issues.numErrors,
        warnings: report.issues.numWarnings,
        infos: report.issues.numInfos,
        hints: report.issues.numHints,
        messages: report.issues.messages.map((m) => `${m.code} ${m.pointer ?? ''}: ${m.message}`),
    };
}

async function decodedMeshes(bytes) {
    const io = new NodeIO()
        .registerExtensions(ALL_EXTENSIONS)
        .registerDependencies({ 'draco3d.decoder': await draco3d.createDecoderModule() });
    const root = (await io.readBinary(bytes)).getRoot();
    const meshOf = new Map(root.listNodes().filter((n) => n.getMesh()).map((n) => [n.getMesh(), n.getName()]));
    return root.listMeshes().map((mesh) => ({
        node: meshOf.get(mesh) ?? '',
        primitives: mesh.listPrimitives().map((primitive) => ({
            material: primitive.getMaterial()?.getName() ?? '',
            vertices: primitive.getAttribute('POSITION')?.getCount() ?? 0,
            indices: primitive.getIndices()?.getCount() ?? 0,
            attributes: primitive.listSemantics(),
        })),
    }));
}

const path = process.argv[2];
if (!path) {
    console.error('usage: node validate.mjs FILE.glb');
    process.exit(2);
}
try {
    const bytes = new Uint8Array(await readFile(path));
    const result = { validator: await khronosReport(bytes, basename(path)), meshes: await decodedMeshes(bytes) };
    console.log(JSON.stringify(result));
} catch (error) {
    console.error(`validate.mjs: ${path}: ${error?.stack ?? error}`);
    process.exit(1);
}
