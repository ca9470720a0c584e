// The body of the baseline GLM loop (palette_glm_loop.h), shared by the builds that must
// run the same C++: the core's per-Highway-target build (palette_glm_loop.cpp) and the
// bench's -O3 -march=native build (bench/native_glm_loop.cpp).
//
// No include guard, on purpose: the includer includes this file inside a namespace of its
// own (one per set of compiler flags: core::HWY_NAMESPACE per target, a bench namespace),
// so that every build's functions are distinct symbols and the linker never swaps one
// build's copy for another's. Include core/skinning/palette_glm_loop.h,
// core/skinning/skinning_math.h and <glm/vec4.hpp> at global scope first. Names from
// outside are written fully qualified (::core::, glm::).
//
// Plain GLM C++, no intrinsics: what the compiler makes of it is the point. Per vertex the
// influences' glm::mat4 skinning matrices are blended, M = sum_k w_k S_jk, then
// y = M (b, 1) and, with normals, n = M (n_bind, 0), normalised when the job asks for it.
// (glm::mat3x4 rows instead of glm::mat4 columns measured slower with every ISA, and
// needs a transposed copy of the palette each frame: docs/benchmarks.md, "The
// baseline".)

template <bool kNormals>
inline void glmFinishVertex(const ::core::GlmPaletteJob& job, std::size_t v, const glm::mat4& m,
                            const float* position) {
    const glm::vec3 b(position[0], position[1], position[2]);
    job.outPositions[v] = glm::vec3(m * glm::vec4(b, 1.0f));
    if constexpr (kNormals) {
        const float* nb = job.mesh->normals.data() + 3 * v;
        const glm::vec3 bind(nb[0], nb[1], nb[2]);
        const glm::vec3 n(m * glm::vec4(bind, 0.0f));
        job.outNormals[v] = job.renormalise ? ::core::normalizeOr(n, bind) : n;
    }
}

template <bool kNormals>
void glmSkinPacked(const ::core::GlmPaletteJob& job) {
    const ::core::PaletteMesh& mesh = *job.mesh;
    const glm::mat4* palette = job.palette.data();
    for (std::size_t v = 0; v < job.outPositions.size(); ++v) {
        const ::core::PaletteVertex& pv = mesh.packed[v];
        const glm::mat4 m =
            palette[pv.joints[0]] * pv.weights[0] + palette[pv.joints[1]] * pv.weights[1] +
            palette[pv.joints[2]] * pv.weights[2] + palette[pv.joints[3]] * pv.weights[3];
        glmFinishVertex<kNormals>(job, v, m, pv.position);
    }
}

template <bool kNormals>
void glmSkinWide(const ::core::GlmPaletteJob& job) {
    const ::core::PaletteMesh& mesh = *job.mesh;
    const glm::mat4* palette = job.palette.data();
    const std::size_t slots = static_cast<std::size_t>(mesh.slotCount);
    for (std::size_t v = 0; v < job.outPositions.size(); ++v) {
        const std::uint16_t* joints = mesh.joints.data() + slots * v;
        const float* weights = mesh.weights.data() + slots * v;
        glm::mat4 m = palette[joints[0]] * weights[0];
        for (std::size_t k = 1; k < slots; ++k) m += palette[joints[k]] * weights[k];
        glmFinishVertex<kNormals>(job, v, m, mesh.positions.data() + 3 * v);
    }
}

// Deforms job's mesh; the caller has checked job.validate().
inline void glmSkinPalette(const ::core::GlmPaletteJob& job) {
    const bool normals = !job.outNormals.empty();
    if (job.mesh->layout == ::core::PaletteLayout::Packed4)
        normals ? glmSkinPacked<true>(job) : glmSkinPacked<false>(job);
    else
        normals ? glmSkinWide<true>(job) : glmSkinWide<false>(job);
}
