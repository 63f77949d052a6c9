// The export's writers, one per format and content (core/export, internal): each fills
// result.bytes (or result.error, or result.cancelled) and result.frames / nodes. buildExport
// (export.cpp) has checked the settings and the preset before it calls them.
#pragma once

#include "export/bake.h"
#include "export/export.h"
#include "motion/motion.h"
#include "preset/scene_meshes.h"

namespace motionlab {

// The motion's glTF (binary: GLB): the object, its key poses and obstacles as settings asks.
void writeMotionGltf(const Motion& motion, const MotionSamples& samples, const SceneMeshes& meshes,
                     const ExportSettings& settings, bool binary, const ExportProgress& progress,
                     ExportResult& result);
// The bug world's glTF (binary: GLB): a node per bug, head and foot, trees and the ring.
void writeBugsGltf(const BugWorldSpec& spec, const BugKeys& keys, bool binary,
                   const ExportProgress& progress, ExportResult& result);

// The motion's CSV: u,time,px,py,pz,qx,qy,qz,qw, a row per sample.
void writeMotionCsv(const Motion& motion, const MotionSamples& samples,
                    const ExportProgress& progress, ExportResult& result);
// The bug world's CSV: a row per bug and key, step,time,id,x,y,heading,vx,vy,omega,out and
// foot<K>_x,_y,_z,_down per foot.
void writeBugsCsv(const BugWorldSpec& spec, const BugKeys& keys, const ExportProgress& progress,
                  ExportResult& result);

}  // namespace motionlab
