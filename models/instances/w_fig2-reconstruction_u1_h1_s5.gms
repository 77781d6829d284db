$offlisting
$offdigit

EQUATIONS
	c02_1_
	c02_2_
	c02_3_
	c03_x_0_0_
	c04_y_0_0_
	c05_heading_0_0_
	c08_face_1__hi
	c08_face_2__hi
	c08_face_3__hi
	c08_face_4__hi
	c08_face_5__hi
	c08_face_6__hi
	c08_face_7__hi
	c08_face_8__hi
	c08_face_9__hi
	c08_face_10__hi
	c08_face_11__hi
	c08_face_12__hi
	c08_face_13__hi
	c08_face_14__hi
	c08_face_15__hi
	c08_face_16__hi
	c08_face_17__hi
	c08_face_18__hi
	c08_face_19__hi
	c08_face_20__hi
	c08_face_21__hi
	c08_face_22__hi
	c08_face_23__hi
	c08_face_24__hi
	c08_face_25__hi
	c08_face_26__hi
	c08_face_27__hi
	c08_face_28__hi
	c08_face_29__hi
	c08_face_30__hi
	c08_face_31__hi
	c08_face_32__hi
	c08_face_33__hi
	c08_face_34__hi
	c08_face_35__hi
	c08_face_36__hi
	c08_face_37__hi
	c08_face_38__hi
	c08_face_39__hi
	c08_face_40__hi
	c09_outside_1__hi
	c09_outside_2__hi
	c09_outside_3__hi
	c09_outside_4__hi
	c09_outside_5__hi
	c09_outside_6__hi
	c09_outside_7__hi
	c09_outside_8__hi
	c15_1__hi
	c15_2__hi
	c15_3__hi
	c15_4__hi
	c15_5__hi
	c15_6__hi
	c15_7__hi
	c15_8__hi
	c15_9__hi
	c15_10__hi
	c15_11__hi
	c15_12__hi
	c15_13__hi
	c15_14__hi
	c15_15__hi
	c15_16__hi
	c15_17__hi
	c15_18__hi
	c15_19__hi
	c15_20__hi
	c15_21__hi
	c15_22__hi
	c15_23__hi
	c15_24__hi
	c15_25__hi
	c15_26__hi
	c15_27__hi
	c15_28__hi
	c15_29__hi
	c15_30__hi
	c15_31__hi
	c15_32__hi
	c15_33__hi
	c15_34__hi
	c15_35__hi
	c15_36__hi
	c15_37__hi
	c15_38__hi
	c15_39__hi
	c15_40__hi
	c15_41__hi
	c15_42__hi
	c15_43__hi
	c15_44__hi
	c15_45__hi
	c15_46__hi
	c15_47__hi
	c15_48__hi
	c15_49__hi
	c15_50__hi
	c15_51__hi
	c15_52__hi
	c15_53__hi
	c15_54__hi
	c15_55__hi
	c15_56__hi
	c15_57__hi
	c15_58__hi
	c15_59__hi
	c15_60__hi
	c15_61__hi
	c15_62__hi
	c15_63__hi
	c15_64__hi
	c15_65__hi
	c15_66__hi
	c15_67__hi
	c15_68__hi
	c15_69__hi
	c15_70__hi
	c15_71__hi
	c15_72__hi
	c15_73__hi
	c15_74__hi
	c15_75__hi
	c15_76__hi
	c15_77__hi
	c15_78__hi
	c15_79__hi
	c15_80__hi
	c15_81__hi
	c15_82__hi
	c15_83__hi
	c15_84__hi
	c15_85__hi
	c15_86__hi
	c15_87__hi
	c15_88__hi
	c15_89__hi
	c15_90__hi
	c15_91__hi
	c15_92__hi
	c15_93__hi
	c15_94__hi
	c15_95__hi
	c15_96__hi
	c15_97__hi
	c15_98__hi
	c15_99__hi
	c15_100__hi
	c15_101__hi
	c15_102__hi
	c15_103__hi
	c15_104__hi
	c15_105__hi
	c15_106__hi
	c15_107__hi
	c15_108__hi
	c15_109__hi
	c15_110__hi
	c15_111__hi
	c15_112__hi
	c15_113__hi
	c15_114__hi
	c15_115__hi
	c15_116__hi
	c15_117__hi
	c15_118__hi
	c15_119__hi
	c15_120__hi
	c15_121__hi
	c15_122__hi
	c15_123__hi
	c15_124__hi
	c15_125__hi
	c15_126__hi
	c15_127__hi
	c15_128__hi
	c15_129__hi
	c15_130__hi
	c15_131__hi
	c15_132__hi
	c15_133__hi
	c15_134__hi
	c15_135__hi
	c15_136__hi
	c15_137__hi
	c15_138__hi
	c15_139__hi
	c15_140__hi
	c15_141__hi
	c15_142__hi
	c15_143__hi
	c15_144__hi
	c15_145__hi
	c15_146__hi
	c15_147__hi
	c15_148__hi
	c15_149__hi
	c15_150__hi
	c15_151__hi
	c15_152__hi
	c15_153__hi
	c15_154__hi
	c15_155__hi
	c15_156__hi
	c15_157__hi
	c15_158__hi
	c15_159__hi
	c15_160__hi
	c15_161__hi
	c15_162__hi
	c15_163__hi
	c15_164__hi
	c15_165__hi
	c15_166__hi
	c15_167__hi
	c15_168__hi
	c15_169__hi
	c15_170__hi
	c15_171__hi
	c15_172__hi
	c15_173__hi
	c15_174__hi
	c15_175__hi
	c15_176__hi
	c15_177__hi
	c15_178__hi
	c15_179__hi
	c15_180__hi
	c15_181__hi
	c15_182__hi
	c15_183__hi
	c15_184__hi
	c15_185__hi
	c15_186__hi
	c15_187__hi
	c15_188__hi
	c15_189__hi
	c15_190__hi
	c15_191__hi
	c15_192__hi
	c15_193__hi
	c15_194__hi
	c15_195__hi
	c15_196__hi
	c15_197__hi
	c15_198__hi
	c15_199__hi
	c15_200__hi
	c15_201__hi
	c15_202__hi
	c15_203__hi
	c15_204__hi
	c15_205__hi
	c15_206__hi
	c15_207__hi
	c15_208__hi
	c15_209__hi
	c15_210__hi
	c15_211__hi
	c15_212__hi
	c15_213__hi
	c15_214__hi
	c15_215__hi
	c15_216__hi
	c15_217__hi
	c15_218__hi
	c15_219__hi
	c15_220__hi
	c15_221__hi
	c15_222__hi
	c15_223__hi
	c15_224__hi
	c15_225__hi
	c15_226__hi
	c15_227__hi
	c15_228__hi
	c15_229__hi
	c15_230__hi
	c15_231__hi
	c15_232__hi
	c15_233__hi
	c15_234__hi
	c15_235__hi
	c15_236__hi
	c15_237__hi
	c15_238__hi
	c15_239__hi
	c15_240__hi
	c15_241__hi
	c15_242__hi
	c15_243__hi
	c15_244__hi
	c15_245__hi
	c15_246__hi
	c15_247__hi
	c15_248__hi
	c15_249__hi
	c15_250__hi
	c15_251__hi
	c15_252__hi
	c15_253__hi
	c15_254__hi
	c15_255__hi
	c15_256__hi
	c15_257__hi
	c15_258__hi
	c15_259__hi
	c15_260__hi
	c15_261__hi
	c15_262__hi
	c15_263__hi
	c15_264__hi
	c15_265__hi
	c15_266__hi
	c15_267__hi
	c15_268__hi
	c15_269__hi
	c15_270__hi
	c15_271__hi
	c15_272__hi
	c15_273__hi
	c15_274__hi
	c15_275__hi
	c15_276__hi
	c15_277__hi
	c15_278__hi
	c15_279__hi
	c15_280__hi
	c15_281__hi
	c15_282__hi
	c15_283__hi
	c15_284__hi
	c15_285__hi
	c15_286__hi
	c15_287__hi
	c15_288__hi
	c16_1__hi
	c16_2__hi
	c16_3__hi
	c16_4__hi
	c16_5__hi
	c16_6__hi
	c16_7__hi
	c16_8__hi
	c16_9__hi
	c16_10__hi
	c16_11__hi
	c16_12__hi
	c16_13__hi
	c16_14__hi
	c16_15__hi
	c16_16__hi
	c16_17__hi
	c16_18__hi
	c16_19__hi
	c16_20__hi
	c16_21__hi
	c16_22__hi
	c16_23__hi
	c16_24__hi
	c16_25__hi
	c16_26__hi
	c16_27__hi
	c16_28__hi
	c16_29__hi
	c16_30__hi
	c16_31__hi
	c16_32__hi
	c16_33__hi
	c16_34__hi
	c16_35__hi
	c16_36__hi
	c16_37__hi
	c16_38__hi
	c16_39__hi
	c16_40__hi
	c16_41__hi
	c16_42__hi
	c16_43__hi
	c16_44__hi
	c16_45__hi
	c16_46__hi
	c16_47__hi
	c16_48__hi
	c16_49__hi
	c16_50__hi
	c16_51__hi
	c16_52__hi
	c16_53__hi
	c16_54__hi
	c16_55__hi
	c16_56__hi
	c16_57__hi
	c16_58__hi
	c16_59__hi
	c16_60__hi
	c16_61__hi
	c16_62__hi
	c16_63__hi
	c16_64__hi
	c16_65__hi
	c16_66__hi
	c16_67__hi
	c16_68__hi
	c16_69__hi
	c16_70__hi
	c16_71__hi
	c16_72__hi
	c16_73__hi
	c16_74__hi
	c16_75__hi
	c16_76__hi
	c16_77__hi
	c16_78__hi
	c16_79__hi
	c16_80__hi
	c16_81__hi
	c16_82__hi
	c16_83__hi
	c16_84__hi
	c16_85__hi
	c16_86__hi
	c16_87__hi
	c16_88__hi
	c16_89__hi
	c16_90__hi
	c16_91__hi
	c16_92__hi
	c16_93__hi
	c16_94__hi
	c16_95__hi
	c16_96__hi
	c16_97__hi
	c16_98__hi
	c16_99__hi
	c16_100__hi
	c16_101__hi
	c16_102__hi
	c16_103__hi
	c16_104__hi
	c16_105__hi
	c16_106__hi
	c16_107__hi
	c16_108__hi
	c16_109__hi
	c16_110__hi
	c16_111__hi
	c16_112__hi
	c16_113__hi
	c16_114__hi
	c16_115__hi
	c16_116__hi
	c16_117__hi
	c16_118__hi
	c16_119__hi
	c16_120__hi
	c16_121__hi
	c16_122__hi
	c16_123__hi
	c16_124__hi
	c16_125__hi
	c16_126__hi
	c16_127__hi
	c16_128__hi
	c16_129__hi
	c16_130__hi
	c16_131__hi
	c16_132__hi
	c16_133__hi
	c16_134__hi
	c16_135__hi
	c16_136__hi
	c16_137__hi
	c16_138__hi
	c16_139__hi
	c16_140__hi
	c16_141__hi
	c16_142__hi
	c16_143__hi
	c16_144__hi
	c16_145__hi
	c16_146__hi
	c16_147__hi
	c16_148__hi
	c16_149__hi
	c16_150__hi
	c16_151__hi
	c16_152__hi
	c16_153__hi
	c16_154__hi
	c16_155__hi
	c16_156__hi
	c16_157__hi
	c16_158__hi
	c16_159__hi
	c16_160__hi
	c16_161__hi
	c16_162__hi
	c16_163__hi
	c16_164__hi
	c16_165__hi
	c16_166__hi
	c16_167__hi
	c16_168__hi
	c16_169__hi
	c16_170__hi
	c16_171__hi
	c16_172__hi
	c16_173__hi
	c16_174__hi
	c16_175__hi
	c16_176__hi
	c16_177__hi
	c16_178__hi
	c16_179__hi
	c16_180__hi
	c16_181__hi
	c16_182__hi
	c16_183__hi
	c16_184__hi
	c16_185__hi
	c16_186__hi
	c16_187__hi
	c16_188__hi
	c16_189__hi
	c16_190__hi
	c16_191__hi
	c16_192__hi
	c16_193__hi
	c16_194__hi
	c16_195__hi
	c16_196__hi
	c16_197__hi
	c16_198__hi
	c16_199__hi
	c16_200__hi
	c16_201__hi
	c16_202__hi
	c16_203__hi
	c16_204__hi
	c16_205__hi
	c16_206__hi
	c16_207__hi
	c16_208__hi
	c16_209__hi
	c16_210__hi
	c16_211__hi
	c16_212__hi
	c16_213__hi
	c16_214__hi
	c16_215__hi
	c16_216__hi
	c16_217__hi
	c16_218__hi
	c16_219__hi
	c16_220__hi
	c16_221__hi
	c16_222__hi
	c16_223__hi
	c16_224__hi
	c16_225__hi
	c16_226__hi
	c16_227__hi
	c16_228__hi
	c16_229__hi
	c16_230__hi
	c16_231__hi
	c16_232__hi
	c16_233__hi
	c16_234__hi
	c16_235__hi
	c16_236__hi
	c16_237__hi
	c16_238__hi
	c16_239__hi
	c16_240__hi
	c16_241__hi
	c16_242__hi
	c16_243__hi
	c16_244__hi
	c16_245__hi
	c16_246__hi
	c16_247__hi
	c16_248__hi
	c16_249__hi
	c16_250__hi
	c16_251__hi
	c16_252__hi
	c16_253__hi
	c16_254__hi
	c16_255__hi
	c16_256__hi
	c16_257__hi
	c16_258__hi
	c16_259__hi
	c16_260__hi
	c16_261__hi
	c16_262__hi
	c16_263__hi
	c16_264__hi
	c16_265__hi
	c16_266__hi
	c16_267__hi
	c16_268__hi
	c16_269__hi
	c16_270__hi
	c16_271__hi
	c16_272__hi
	c16_273__hi
	c16_274__hi
	c16_275__hi
	c16_276__hi
	c16_277__hi
	c16_278__hi
	c16_279__hi
	c16_280__hi
	c16_281__hi
	c16_282__hi
	c16_283__hi
	c16_284__hi
	c16_285__hi
	c16_286__hi
	c16_287__hi
	c16_288__hi
	c17_19_1__hi
	c17_19_2__hi
	c17_19_3__hi
	c17_19_4__hi
	c17_19_5__hi
	c17_19_6__hi
	c17_19_7__hi
	c17_19_8__hi
	c17_19_9__hi
	c17_19_10__hi
	c17_19_11__hi
	c17_19_12__hi
	c17_19_13__hi
	c17_19_14__hi
	c17_19_15__hi
	c17_19_16__hi
	c17_19_17__hi
	c17_19_18__hi
	c17_19_19__hi
	c17_19_20__hi
	c17_19_21__hi
	c17_19_22__hi
	c17_19_23__hi
	c17_19_24__hi
	c17_19_25__hi
	c17_19_26__hi
	c17_19_27__hi
	c17_19_28__hi
	c17_19_29__hi
	c17_19_30__hi
	c17_19_31__hi
	c17_19_32__hi
	c17_19_33__hi
	c17_19_34__hi
	c17_19_35__hi
	c17_19_36__hi
	c17_19_37__hi
	c17_19_38__hi
	c17_19_39__hi
	c17_19_40__hi
	c17_19_41__hi
	c17_19_42__hi
	c17_19_43__hi
	c17_19_44__hi
	c17_19_45__hi
	c17_19_46__hi
	c17_19_47__hi
	c17_19_48__hi
	c17_19_49__hi
	c17_19_50__hi
	c17_19_51__hi
	c17_19_52__hi
	c17_19_53__hi
	c17_19_54__hi
	c17_19_55__hi
	c17_19_56__hi
	c17_19_57__hi
	c17_19_58__hi
	c17_19_59__hi
	c17_19_60__hi
	c17_19_61__hi
	c17_19_62__hi
	c17_19_63__hi
	c17_19_64__hi
	c17_19_65__hi
	c17_19_66__hi
	c17_19_67__hi
	c17_19_68__hi
	c17_19_69__hi
	c17_19_70__hi
	c17_19_71__hi
	c17_19_72__hi
	c17_19_73__hi
	c17_19_74__hi
	c17_19_75__hi
	c17_19_76__hi
	c17_19_77__hi
	c17_19_78__hi
	c17_19_79__hi
	c17_19_80__hi
	c17_19_81__hi
	c17_19_82__hi
	c17_19_83__hi
	c17_19_84__hi
	c17_19_85__hi
	c17_19_86__hi
	c17_19_87__hi
	c17_19_88__hi
	c17_19_89__hi
	c17_19_90__hi
	c17_19_91__hi
	c17_19_92__hi
	c17_19_93__hi
	c17_19_94__hi
	c17_19_95__hi
	c17_19_96__hi
	c17_19_97__hi
	c17_19_98__hi
	c17_19_99__hi
	c17_19_100__hi
	c17_19_101__hi
	c17_19_102__hi
	c17_19_103__hi
	c17_19_104__hi
	c17_19_105__hi
	c17_19_106__hi
	c17_19_107__hi
	c17_19_108__hi
	c17_19_109__hi
	c17_19_110__hi
	c17_19_111__hi
	c17_19_112__hi
	c17_19_113__hi
	c17_19_114__hi
	c17_19_115__hi
	c17_19_116__hi
	c17_19_117__hi
	c17_19_118__hi
	c17_19_119__hi
	c17_19_120__hi
	c17_19_121__hi
	c17_19_122__hi
	c17_19_123__hi
	c17_19_124__hi
	c17_19_125__hi
	c17_19_126__hi
	c17_19_127__hi
	c17_19_128__hi
	c17_19_129__hi
	c17_19_130__hi
	c17_19_131__hi
	c17_19_132__hi
	c17_19_133__hi
	c17_19_134__hi
	c17_19_135__hi
	c17_19_136__hi
	c17_19_137__hi
	c17_19_138__hi
	c17_19_139__hi
	c17_19_140__hi
	c17_19_141__hi
	c17_19_142__hi
	c17_19_143__hi
	c17_19_144__hi
	c21_22_1__hi
	c21_22_2__hi
	c21_22_3__hi
	c21_22_4__hi
	c21_22_5__hi
	c21_22_6__hi
	c21_22_7__hi
	c21_22_8__hi
	c21_22_9__hi
	c21_22_10__hi
	c21_22_11__hi
	c21_22_12__hi
	c21_22_13__hi
	c21_22_14__hi
	c21_22_15__hi
	c21_22_16__hi
	c21_22_17__hi
	c21_22_18__hi
	c21_22_19__hi
	c21_22_20__hi
	c21_22_21__hi
	c21_22_22__hi
	c21_22_23__hi
	c21_22_24__hi
	c21_22_25__hi
	c21_22_26__hi
	c21_22_27__hi
	c21_22_28__hi
	c21_22_29__hi
	c21_22_30__hi
	c21_22_31__hi
	c21_22_32__hi
	c21_22_33__hi
	c21_22_34__hi
	c21_22_35__hi
	c21_22_36__hi
	c21_22_37__hi
	c21_22_38__hi
	c21_22_39__hi
	c21_22_40__hi
	c21_22_41__hi
	c21_22_42__hi
	c21_22_43__hi
	c21_22_44__hi
	c21_22_45__hi
	c21_22_46__hi
	c21_22_47__hi
	c21_22_48__hi
	c21_22_49__hi
	c21_22_50__hi
	c21_22_51__hi
	c21_22_52__hi
	c21_22_53__hi
	c21_22_54__hi
	c21_22_55__hi
	c21_22_56__hi
	c21_22_57__hi
	c21_22_58__hi
	c21_22_59__hi
	c21_22_60__hi
	c21_22_61__hi
	c21_22_62__hi
	c21_22_63__hi
	c21_22_64__hi
	c21_22_65__hi
	c21_22_66__hi
	c21_22_67__hi
	c21_22_68__hi
	c21_22_69__hi
	c21_22_70__hi
	c21_22_71__hi
	c21_22_72__hi
	c21_22_73__hi
	c21_22_74__hi
	c21_22_75__hi
	c21_22_76__hi
	c21_22_77__hi
	c21_22_78__hi
	c21_22_79__hi
	c21_22_80__hi
	c21_22_81__hi
	c21_22_82__hi
	c21_22_83__hi
	c21_22_84__hi
	c21_22_85__hi
	c21_22_86__hi
	c21_22_87__hi
	c21_22_88__hi
	c21_22_89__hi
	c21_22_90__hi
	c21_22_91__hi
	c21_22_92__hi
	c21_22_93__hi
	c21_22_94__hi
	c21_22_95__hi
	c21_22_96__hi
	c21_22_97__hi
	c21_22_98__hi
	c21_22_99__hi
	c21_22_100__hi
	c21_22_101__hi
	c21_22_102__hi
	c21_22_103__hi
	c21_22_104__hi
	c21_22_105__hi
	c21_22_106__hi
	c21_22_107__hi
	c21_22_108__hi
	c21_22_109__hi
	c21_22_110__hi
	c21_22_111__hi
	c21_22_112__hi
	c21_22_113__hi
	c21_22_114__hi
	c21_22_115__hi
	c21_22_116__hi
	c21_22_117__hi
	c21_22_118__hi
	c21_22_119__hi
	c21_22_120__hi
	c21_22_121__hi
	c21_22_122__hi
	c21_22_123__hi
	c21_22_124__hi
	c21_22_125__hi
	c21_22_126__hi
	c21_22_127__hi
	c21_22_128__hi
	c21_22_129__hi
	c21_22_130__hi
	c21_22_131__hi
	c21_22_132__hi
	c21_22_133__hi
	c21_22_134__hi
	c21_22_135__hi
	c21_22_136__hi
	c21_22_137__hi
	c21_22_138__hi
	c21_22_139__hi
	c21_22_140__hi
	c21_22_141__hi
	c21_22_142__hi
	c21_22_143__hi
	c21_22_144__hi
	c24_25_1__hi
	c24_25_2__hi
	c24_25_3__hi
	c24_25_4__hi
	c24_25_5__hi
	c24_25_6__hi
	c24_25_7__hi
	c24_25_8__hi
	c24_25_9__hi
	c24_25_10__hi
	c24_25_11__hi
	c24_25_12__hi
	c24_25_13__hi
	c24_25_14__hi
	c24_25_15__hi
	c24_25_16__hi
	c24_25_17__hi
	c24_25_18__hi
	c24_25_19__hi
	c24_25_20__hi
	c24_25_21__hi
	c24_25_22__hi
	c24_25_23__hi
	c24_25_24__hi
	c24_25_25__hi
	c24_25_26__hi
	c24_25_27__hi
	segment_side_1__hi
	segment_side_2__hi
	segment_side_3__hi
	segment_side_4__hi
	segment_side_5__hi
	segment_side_6__hi
	segment_side_7__hi
	segment_side_8__hi
	segment_side_9__hi
	segment_side_10__hi
	segment_side_11__hi
	segment_side_12__hi
	segment_side_13__hi
	segment_side_14__hi
	segment_side_15__hi
	segment_side_16__hi
	segment_side_17__hi
	segment_side_18__hi
	segment_side_19__hi
	segment_side_20__hi
	segment_side_21__hi
	segment_side_22__hi
	segment_side_23__hi
	segment_side_24__hi
	segment_side_25__hi
	segment_side_26__hi
	segment_side_27__hi
	segment_side_28__hi
	segment_side_29__hi
	segment_side_30__hi
	segment_side_31__hi
	segment_side_32__hi
	segment_side_33__hi
	segment_side_34__hi
	segment_side_35__hi
	segment_side_36__hi
	segment_side_37__hi
	segment_side_38__hi
	segment_side_39__hi
	segment_side_40__hi
	segment_side_41__hi
	segment_side_42__hi
	segment_side_43__hi
	segment_side_44__hi
	segment_side_45__hi
	segment_side_46__hi
	segment_side_47__hi
	segment_side_48__hi
	segment_side_49__hi
	segment_side_50__hi
	segment_side_51__hi
	segment_side_52__hi
	segment_side_53__hi
	segment_side_54__hi
	segment_side_55__hi
	segment_side_56__hi
	segment_side_57__hi
	segment_side_58__hi
	segment_side_59__hi
	segment_side_60__hi
	segment_side_61__hi
	segment_side_62__hi
	segment_side_63__hi
	segment_side_64__hi
	segment_side_65__hi
	segment_side_66__hi
	segment_side_67__hi
	segment_side_68__hi
	segment_side_69__hi
	segment_side_70__hi
	segment_side_71__hi
	segment_side_72__hi
	segment_side_73__hi
	segment_side_74__hi
	segment_side_75__hi
	segment_side_76__hi
	segment_side_77__hi
	segment_side_78__hi
	segment_side_79__hi
	segment_side_80__hi
	segment_side_81__hi
	segment_side_82__hi
	segment_side_83__hi
	segment_side_84__hi
	segment_side_85__hi
	segment_side_86__hi
	segment_side_87__hi
	segment_side_88__hi
	segment_side_89__hi
	segment_side_90__hi
	segment_side_91__hi
	segment_side_92__hi
	segment_side_93__hi
	segment_side_94__hi
	segment_side_95__hi
	segment_side_96__hi
	segment_side_97__hi
	segment_side_98__hi
	segment_side_99__hi
	segment_side_100__hi
	segment_side_101__hi
	segment_side_102__hi
	segment_side_103__hi
	segment_side_104__hi
	segment_side_105__hi
	segment_side_106__hi
	segment_side_107__hi
	segment_side_108__hi
	segment_side_109__hi
	segment_side_110__hi
	segment_side_111__hi
	segment_side_112__hi
	segment_side_113__hi
	segment_side_114__hi
	segment_side_115__hi
	segment_side_116__hi
	segment_side_117__hi
	segment_side_118__hi
	segment_side_119__hi
	segment_side_120__hi
	segment_side_121__hi
	segment_side_122__hi
	segment_side_123__hi
	segment_side_124__hi
	segment_side_125__hi
	segment_side_126__hi
	segment_side_127__hi
	segment_side_128__hi
	segment_side_129__hi
	segment_side_130__hi
	segment_side_131__hi
	segment_side_132__hi
	segment_side_133__hi
	segment_side_134__hi
	segment_side_135__hi
	segment_side_136__hi
	segment_side_137__hi
	segment_side_138__hi
	segment_side_139__hi
	segment_side_140__hi
	segment_side_141__hi
	segment_side_142__hi
	segment_side_143__hi
	segment_side_144__hi
	c10_select_1__hi
	c10_select_2__hi
	c10_select_3__hi
	c10_select_4__hi
	c10_select_5__hi
	c10_select_6__hi
	c13_symmetry_1_
	c13_symmetry_2_
	c13_symmetry_3_
	c13_symmetry_4_
	c13_symmetry_5_
	c13_symmetry_6_
	c13_symmetry_7_
	c13_symmetry_8_
	c13_symmetry_9_
	c13_symmetry_10_
	c13_symmetry_11_
	c13_symmetry_12_
	c13_symmetry_13_
	c13_symmetry_14_
	c13_symmetry_15_
	c13_symmetry_16_
	c13_symmetry_17_
	c13_symmetry_18_
	c13_symmetry_19_
	c13_symmetry_20_
	c13_symmetry_21_
	c13_symmetry_22_
	c13_symmetry_23_
	c13_symmetry_24_
	c13_symmetry_25_
	c13_symmetry_26_
	c13_symmetry_27_
	c13_symmetry_28_
	c13_symmetry_29_
	c13_symmetry_30_
	c13_symmetry_31_
	c13_symmetry_32_
	c13_symmetry_33_
	c13_symmetry_34_
	c13_symmetry_35_
	c13_symmetry_36_
	c13_symmetry_37_
	c13_symmetry_38_
	c13_symmetry_39_
	c13_symmetry_40_
	c13_symmetry_41_
	c13_symmetry_42_
	c13_symmetry_43_
	c13_symmetry_44_
	c13_symmetry_45_
	c13_symmetry_46_
	c13_symmetry_47_
	c13_symmetry_48_
	c13_symmetry_49_
	c13_symmetry_50_
	c13_symmetry_51_
	c13_symmetry_52_
	c13_symmetry_53_
	c13_symmetry_54_
	c13_predict_0_1_0_0_
	c13_predict_0_1_0_1_
	c13_predict_0_1_0_2_
	c13_predict_0_1_0_3_
	c13_predict_0_1_1_0_
	c13_predict_0_1_1_1_
	c13_predict_0_1_1_2_
	c13_predict_0_1_1_3_
	c13_predict_0_1_2_0_
	c13_predict_0_1_2_1_
	c13_predict_0_1_2_2_
	c13_predict_0_1_2_3_
	c13_predict_0_1_3_0_
	c13_predict_0_1_3_1_
	c13_predict_0_1_3_2_
	c13_predict_0_1_3_3_
	c13_predict_1_1_0_0_
	c13_predict_1_1_0_1_
	c13_predict_1_1_0_2_
	c13_predict_1_1_0_3_
	c13_predict_1_1_1_0_
	c13_predict_1_1_1_1_
	c13_predict_1_1_1_2_
	c13_predict_1_1_1_3_
	c13_predict_1_1_2_0_
	c13_predict_1_1_2_1_
	c13_predict_1_1_2_2_
	c13_predict_1_1_2_3_
	c13_predict_1_1_3_0_
	c13_predict_1_1_3_1_
	c13_predict_1_1_3_2_
	c13_predict_1_1_3_3_
	c13_predict_2_1_0_0_
	c13_predict_2_1_0_1_
	c13_predict_2_1_0_2_
	c13_predict_2_1_0_3_
	c13_predict_2_1_1_0_
	c13_predict_2_1_1_1_
	c13_predict_2_1_1_2_
	c13_predict_2_1_1_3_
	c13_predict_2_1_2_0_
	c13_predict_2_1_2_1_
	c13_predict_2_1_2_2_
	c13_predict_2_1_2_3_
	c13_predict_2_1_3_0_
	c13_predict_2_1_3_1_
	c13_predict_2_1_3_2_
	c13_predict_2_1_3_3_
	c13_prior_inverse_0_1_0_0_
	c13_prior_inverse_0_1_0_1_
	c13_prior_inverse_0_1_0_2_
	c13_prior_inverse_0_1_0_3_
	c13_prior_inverse_0_1_1_0_
	c13_prior_inverse_0_1_1_1_
	c13_prior_inverse_0_1_1_2_
	c13_prior_inverse_0_1_1_3_
	c13_prior_inverse_0_1_2_0_
	c13_prior_inverse_0_1_2_1_
	c13_prior_inverse_0_1_2_2_
	c13_prior_inverse_0_1_2_3_
	c13_prior_inverse_0_1_3_0_
	c13_prior_inverse_0_1_3_1_
	c13_prior_inverse_0_1_3_2_
	c13_prior_inverse_0_1_3_3_
	c13_prior_inverse_1_1_0_0_
	c13_prior_inverse_1_1_0_1_
	c13_prior_inverse_1_1_0_2_
	c13_prior_inverse_1_1_0_3_
	c13_prior_inverse_1_1_1_0_
	c13_prior_inverse_1_1_1_1_
	c13_prior_inverse_1_1_1_2_
	c13_prior_inverse_1_1_1_3_
	c13_prior_inverse_1_1_2_0_
	c13_prior_inverse_1_1_2_1_
	c13_prior_inverse_1_1_2_2_
	c13_prior_inverse_1_1_2_3_
	c13_prior_inverse_1_1_3_0_
	c13_prior_inverse_1_1_3_1_
	c13_prior_inverse_1_1_3_2_
	c13_prior_inverse_1_1_3_3_
	c13_prior_inverse_2_1_0_0_
	c13_prior_inverse_2_1_0_1_
	c13_prior_inverse_2_1_0_2_
	c13_prior_inverse_2_1_0_3_
	c13_prior_inverse_2_1_1_0_
	c13_prior_inverse_2_1_1_1_
	c13_prior_inverse_2_1_1_2_
	c13_prior_inverse_2_1_1_3_
	c13_prior_inverse_2_1_2_0_
	c13_prior_inverse_2_1_2_1_
	c13_prior_inverse_2_1_2_2_
	c13_prior_inverse_2_1_2_3_
	c13_prior_inverse_2_1_3_0_
	c13_prior_inverse_2_1_3_1_
	c13_prior_inverse_2_1_3_2_
	c13_prior_inverse_2_1_3_3_
	lift_1_
	lift_2_
	lift_3_
	lift_4_
	lift_5_
	lift_6_
	lift_7_
	lift_8_
	lift_9_
	lift_10_
	lift_11_
	lift_12_
	lift_13_
	lift_14_
	lift_15_
	lift_16_
	lift_17_
	lift_18_
	lift_19_
	lift_20_
	lift_21_
	c10_14_update_1_
	c10_14_update_2_
	c10_14_update_3_
	c10_14_update_4_
	c10_14_update_5_
	c10_14_update_6_
	c10_14_update_7_
	c10_14_update_8_
	c10_14_update_9_
	c10_14_update_10_
	c10_14_update_11_
	c10_14_update_12_
	c10_14_update_13_
	c10_14_update_14_
	c10_14_update_15_
	c10_14_update_16_
	c10_14_update_17_
	c10_14_update_18_
	c10_14_update_19_
	c10_14_update_20_
	c10_14_update_21_
	c10_14_update_22_
	c10_14_update_23_
	c10_14_update_24_
	c10_14_update_25_
	c10_14_update_26_
	c10_14_update_27_
	c10_14_update_28_
	c10_14_update_29_
	c10_14_update_30_
	c10_14_update_31_
	c10_14_update_32_
	c10_14_update_33_
	c10_14_update_34_
	c10_14_update_35_
	c10_14_update_36_
	c10_14_update_37_
	c10_14_update_38_
	c10_14_update_39_
	c10_14_update_40_
	c10_14_update_41_
	c10_14_update_42_
	c10_14_update_43_
	c10_14_update_44_
	c10_14_update_45_
	c10_14_update_46_
	c10_14_update_47_
	c10_14_update_48_
	obj;

BINARY VARIABLES
	mu_0_1_2_
	mu_0_1_3_
	mu_0_1_4_
	mu_0_1_6_
	mu_0_1_7_
	mu_0_1_8_
	mu_0_1_9_
	mu_0_1_11_
	mu_0_1_12_
	mu_0_1_14_
	mu_0_1_16_
	mu_0_1_17_
	mu_0_1_19_
	mu_0_1_22_
	mu_0_1_23_
	mu_0_1_24_
	mu_0_1_26_
	mu_0_1_27_
	mu_0_1_28_
	mu_0_1_29_
	mu_0_1_31_
	mu_0_1_32_
	mu_0_1_34_
	mu_0_1_36_
	mu_0_1_37_
	mu_0_1_39_
	mu_0_1_0_
	mu_0_1_1_
	mu_0_1_5_
	mu_0_1_10_
	mu_0_1_13_
	mu_0_1_15_
	mu_0_1_18_
	mu_0_1_20_
	mu_0_1_21_
	mu_0_1_25_
	mu_0_1_30_
	mu_0_1_33_
	mu_0_1_35_
	mu_0_1_38_
	phi_bar_0_1_0_2_0_
	phi_bar_0_1_0_2_1_
	phi_bar_0_1_0_2_2_
	phi_bar_0_1_0_2_3_
	phi_bar_0_1_0_3_0_
	phi_bar_0_1_0_3_1_
	phi_bar_0_1_0_3_2_
	phi_bar_0_1_0_3_3_
	phi_bar_0_1_0_4_0_
	phi_bar_0_1_0_4_1_
	phi_bar_0_1_0_4_2_
	phi_bar_0_1_0_4_3_
	phi_bar_0_1_0_6_0_
	phi_bar_0_1_0_6_1_
	phi_bar_0_1_0_6_2_
	phi_bar_0_1_0_6_3_
	phi_bar_0_1_0_7_0_
	phi_bar_0_1_0_7_1_
	phi_bar_0_1_0_7_2_
	phi_bar_0_1_0_7_3_
	phi_bar_0_1_0_9_0_
	phi_bar_0_1_0_9_1_
	phi_bar_0_1_0_9_2_
	phi_bar_0_1_0_9_3_
	phi_bar_0_1_0_11_0_
	phi_bar_0_1_0_11_1_
	phi_bar_0_1_0_11_2_
	phi_bar_0_1_0_11_3_
	phi_bar_0_1_0_12_0_
	phi_bar_0_1_0_12_1_
	phi_bar_0_1_0_12_2_
	phi_bar_0_1_0_12_3_
	phi_bar_0_1_0_14_0_
	phi_bar_0_1_0_14_1_
	phi_bar_0_1_0_14_2_
	phi_bar_0_1_0_14_3_
	phi_bar_0_1_0_16_0_
	phi_bar_0_1_0_16_1_
	phi_bar_0_1_0_16_2_
	phi_bar_0_1_0_16_3_
	phi_bar_0_1_0_17_0_
	phi_bar_0_1_0_17_1_
	phi_bar_0_1_0_17_2_
	phi_bar_0_1_0_17_3_
	phi_bar_0_1_0_19_0_
	phi_bar_0_1_0_19_1_
	phi_bar_0_1_0_19_2_
	phi_bar_0_1_0_19_3_
	phi_bar_0_1_0_22_0_
	phi_bar_0_1_0_22_1_
	phi_bar_0_1_0_22_2_
	phi_bar_0_1_0_22_3_
	phi_bar_0_1_0_23_0_
	phi_bar_0_1_0_23_1_
	phi_bar_0_1_0_23_2_
	phi_bar_0_1_0_23_3_
	phi_bar_0_1_0_24_0_
	phi_bar_0_1_0_24_1_
	phi_bar_0_1_0_24_2_
	phi_bar_0_1_0_24_3_
	phi_bar_0_1_0_26_0_
	phi_bar_0_1_0_26_1_
	phi_bar_0_1_0_26_2_
	phi_bar_0_1_0_26_3_
	phi_bar_0_1_0_27_0_
	phi_bar_0_1_0_27_1_
	phi_bar_0_1_0_27_2_
	phi_bar_0_1_0_27_3_
	phi_bar_0_1_0_29_0_
	phi_bar_0_1_0_29_1_
	phi_bar_0_1_0_29_2_
	phi_bar_0_1_0_29_3_
	phi_bar_0_1_0_31_0_
	phi_bar_0_1_0_31_1_
	phi_bar_0_1_0_31_2_
	phi_bar_0_1_0_31_3_
	phi_bar_0_1_0_32_0_
	phi_bar_0_1_0_32_1_
	phi_bar_0_1_0_32_2_
	phi_bar_0_1_0_32_3_
	phi_bar_0_1_0_34_0_
	phi_bar_0_1_0_34_1_
	phi_bar_0_1_0_34_2_
	phi_bar_0_1_0_34_3_
	phi_bar_0_1_0_36_0_
	phi_bar_0_1_0_36_1_
	phi_bar_0_1_0_36_2_
	phi_bar_0_1_0_36_3_
	phi_bar_0_1_0_37_0_
	phi_bar_0_1_0_37_1_
	phi_bar_0_1_0_37_2_
	phi_bar_0_1_0_37_3_
	phi_bar_0_1_0_39_0_
	phi_bar_0_1_0_39_1_
	phi_bar_0_1_0_39_2_
	phi_bar_0_1_0_39_3_
	phi_bar_0_1_1_2_0_
	phi_bar_0_1_1_2_1_
	phi_bar_0_1_1_2_2_
	phi_bar_0_1_1_2_3_
	phi_bar_0_1_1_3_0_
	phi_bar_0_1_1_3_1_
	phi_bar_0_1_1_3_2_
	phi_bar_0_1_1_3_3_
	phi_bar_0_1_1_4_0_
	phi_bar_0_1_1_4_1_
	phi_bar_0_1_1_4_2_
	phi_bar_0_1_1_4_3_
	phi_bar_0_1_1_7_0_
	phi_bar_0_1_1_7_1_
	phi_bar_0_1_1_7_2_
	phi_bar_0_1_1_7_3_
	phi_bar_0_1_1_8_0_
	phi_bar_0_1_1_8_1_
	phi_bar_0_1_1_8_2_
	phi_bar_0_1_1_8_3_
	phi_bar_0_1_1_9_0_
	phi_bar_0_1_1_9_1_
	phi_bar_0_1_1_9_2_
	phi_bar_0_1_1_9_3_
	phi_bar_0_1_1_12_0_
	phi_bar_0_1_1_12_1_
	phi_bar_0_1_1_12_2_
	phi_bar_0_1_1_12_3_
	phi_bar_0_1_1_13_0_
	phi_bar_0_1_1_13_1_
	phi_bar_0_1_1_13_2_
	phi_bar_0_1_1_13_3_
	phi_bar_0_1_1_14_0_
	phi_bar_0_1_1_14_1_
	phi_bar_0_1_1_14_2_
	phi_bar_0_1_1_14_3_
	phi_bar_0_1_1_17_0_
	phi_bar_0_1_1_17_1_
	phi_bar_0_1_1_17_2_
	phi_bar_0_1_1_17_3_
	phi_bar_0_1_1_18_0_
	phi_bar_0_1_1_18_1_
	phi_bar_0_1_1_18_2_
	phi_bar_0_1_1_18_3_
	phi_bar_0_1_1_19_0_
	phi_bar_0_1_1_19_1_
	phi_bar_0_1_1_19_2_
	phi_bar_0_1_1_19_3_
	phi_bar_0_1_1_22_0_
	phi_bar_0_1_1_22_1_
	phi_bar_0_1_1_22_2_
	phi_bar_0_1_1_22_3_
	phi_bar_0_1_1_23_0_
	phi_bar_0_1_1_23_1_
	phi_bar_0_1_1_23_2_
	phi_bar_0_1_1_23_3_
	phi_bar_0_1_1_24_0_
	phi_bar_0_1_1_24_1_
	phi_bar_0_1_1_24_2_
	phi_bar_0_1_1_24_3_
	phi_bar_0_1_1_27_0_
	phi_bar_0_1_1_27_1_
	phi_bar_0_1_1_27_2_
	phi_bar_0_1_1_27_3_
	phi_bar_0_1_1_28_0_
	phi_bar_0_1_1_28_1_
	phi_bar_0_1_1_28_2_
	phi_bar_0_1_1_28_3_
	phi_bar_0_1_1_29_0_
	phi_bar_0_1_1_29_1_
	phi_bar_0_1_1_29_2_
	phi_bar_0_1_1_29_3_
	phi_bar_0_1_1_32_0_
	phi_bar_0_1_1_32_1_
	phi_bar_0_1_1_32_2_
	phi_bar_0_1_1_32_3_
	phi_bar_0_1_1_33_0_
	phi_bar_0_1_1_33_1_
	phi_bar_0_1_1_33_2_
	phi_bar_0_1_1_33_3_
	phi_bar_0_1_1_34_0_
	phi_bar_0_1_1_34_1_
	phi_bar_0_1_1_34_2_
	phi_bar_0_1_1_34_3_
	phi_bar_0_1_1_37_0_
	phi_bar_0_1_1_37_1_
	phi_bar_0_1_1_37_2_
	phi_bar_0_1_1_37_3_
	phi_bar_0_1_1_38_0_
	phi_bar_0_1_1_38_1_
	phi_bar_0_1_1_38_2_
	phi_bar_0_1_1_38_3_
	phi_bar_0_1_1_39_0_
	phi_bar_0_1_1_39_1_
	phi_bar_0_1_1_39_2_
	phi_bar_0_1_1_39_3_
	phi_bar_0_1_2_2_0_
	phi_bar_0_1_2_2_1_
	phi_bar_0_1_2_2_2_
	phi_bar_0_1_2_2_3_
	phi_bar_0_1_2_3_0_
	phi_bar_0_1_2_3_1_
	phi_bar_0_1_2_3_2_
	phi_bar_0_1_2_3_3_
	phi_bar_0_1_2_4_0_
	phi_bar_0_1_2_4_1_
	phi_bar_0_1_2_4_2_
	phi_bar_0_1_2_4_3_
	phi_bar_0_1_2_7_0_
	phi_bar_0_1_2_7_1_
	phi_bar_0_1_2_7_2_
	phi_bar_0_1_2_7_3_
	phi_bar_0_1_2_8_0_
	phi_bar_0_1_2_8_1_
	phi_bar_0_1_2_8_2_
	phi_bar_0_1_2_8_3_
	phi_bar_0_1_2_9_0_
	phi_bar_0_1_2_9_1_
	phi_bar_0_1_2_9_2_
	phi_bar_0_1_2_9_3_
	phi_bar_0_1_2_12_0_
	phi_bar_0_1_2_12_1_
	phi_bar_0_1_2_12_2_
	phi_bar_0_1_2_12_3_
	phi_bar_0_1_2_13_0_
	phi_bar_0_1_2_13_1_
	phi_bar_0_1_2_13_2_
	phi_bar_0_1_2_13_3_
	phi_bar_0_1_2_14_0_
	phi_bar_0_1_2_14_1_
	phi_bar_0_1_2_14_2_
	phi_bar_0_1_2_14_3_
	phi_bar_0_1_2_17_0_
	phi_bar_0_1_2_17_1_
	phi_bar_0_1_2_17_2_
	phi_bar_0_1_2_17_3_
	phi_bar_0_1_2_18_0_
	phi_bar_0_1_2_18_1_
	phi_bar_0_1_2_18_2_
	phi_bar_0_1_2_18_3_
	phi_bar_0_1_2_19_0_
	phi_bar_0_1_2_19_1_
	phi_bar_0_1_2_19_2_
	phi_bar_0_1_2_19_3_
	phi_bar_0_1_2_22_0_
	phi_bar_0_1_2_22_1_
	phi_bar_0_1_2_22_2_
	phi_bar_0_1_2_22_3_
	phi_bar_0_1_2_23_0_
	phi_bar_0_1_2_23_1_
	phi_bar_0_1_2_23_2_
	phi_bar_0_1_2_23_3_
	phi_bar_0_1_2_24_0_
	phi_bar_0_1_2_24_1_
	phi_bar_0_1_2_24_2_
	phi_bar_0_1_2_24_3_
	phi_bar_0_1_2_27_0_
	phi_bar_0_1_2_27_1_
	phi_bar_0_1_2_27_2_
	phi_bar_0_1_2_27_3_
	phi_bar_0_1_2_28_0_
	phi_bar_0_1_2_28_1_
	phi_bar_0_1_2_28_2_
	phi_bar_0_1_2_28_3_
	phi_bar_0_1_2_29_0_
	phi_bar_0_1_2_29_1_
	phi_bar_0_1_2_29_2_
	phi_bar_0_1_2_29_3_
	phi_bar_0_1_2_32_0_
	phi_bar_0_1_2_32_1_
	phi_bar_0_1_2_32_2_
	phi_bar_0_1_2_32_3_
	phi_bar_0_1_2_33_0_
	phi_bar_0_1_2_33_1_
	phi_bar_0_1_2_33_2_
	phi_bar_0_1_2_33_3_
	phi_bar_0_1_2_34_0_
	phi_bar_0_1_2_34_1_
	phi_bar_0_1_2_34_2_
	phi_bar_0_1_2_34_3_
	phi_bar_0_1_2_37_0_
	phi_bar_0_1_2_37_1_
	phi_bar_0_1_2_37_2_
	phi_bar_0_1_2_37_3_
	phi_bar_0_1_2_38_0_
	phi_bar_0_1_2_38_1_
	phi_bar_0_1_2_38_2_
	phi_bar_0_1_2_38_3_
	phi_bar_0_1_2_39_0_
	phi_bar_0_1_2_39_1_
	phi_bar_0_1_2_39_2_
	phi_bar_0_1_2_39_3_
	beta_0_1_0_2_
	omega_0_1_0_2_
	beta_0_1_0_3_
	omega_0_1_0_3_
	beta_0_1_0_4_
	omega_0_1_0_4_
	beta_0_1_0_6_
	omega_0_1_0_6_
	beta_0_1_0_7_
	omega_0_1_0_7_
	beta_0_1_0_9_
	omega_0_1_0_9_
	beta_0_1_0_11_
	omega_0_1_0_11_
	beta_0_1_0_12_
	omega_0_1_0_12_
	beta_0_1_0_14_
	omega_0_1_0_14_
	beta_0_1_0_16_
	omega_0_1_0_16_
	beta_0_1_0_17_
	omega_0_1_0_17_
	beta_0_1_0_19_
	omega_0_1_0_19_
	beta_0_1_0_22_
	omega_0_1_0_22_
	beta_0_1_0_23_
	omega_0_1_0_23_
	beta_0_1_0_24_
	omega_0_1_0_24_
	beta_0_1_0_26_
	omega_0_1_0_26_
	beta_0_1_0_27_
	omega_0_1_0_27_
	beta_0_1_0_29_
	omega_0_1_0_29_
	beta_0_1_0_31_
	omega_0_1_0_31_
	beta_0_1_0_32_
	omega_0_1_0_32_
	beta_0_1_0_34_
	omega_0_1_0_34_
	beta_0_1_0_36_
	omega_0_1_0_36_
	beta_0_1_0_37_
	omega_0_1_0_37_
	beta_0_1_0_39_
	omega_0_1_0_39_
	beta_0_1_1_2_
	omega_0_1_1_2_
	beta_0_1_1_3_
	omega_0_1_1_3_
	beta_0_1_1_4_
	omega_0_1_1_4_
	beta_0_1_1_7_
	omega_0_1_1_7_
	beta_0_1_1_8_
	omega_0_1_1_8_
	beta_0_1_1_9_
	omega_0_1_1_9_
	beta_0_1_1_12_
	omega_0_1_1_12_
	beta_0_1_1_13_
	omega_0_1_1_13_
	beta_0_1_1_14_
	omega_0_1_1_14_
	beta_0_1_1_17_
	omega_0_1_1_17_
	beta_0_1_1_18_
	omega_0_1_1_18_
	beta_0_1_1_19_
	omega_0_1_1_19_
	beta_0_1_1_22_
	omega_0_1_1_22_
	beta_0_1_1_23_
	omega_0_1_1_23_
	beta_0_1_1_24_
	omega_0_1_1_24_
	beta_0_1_1_27_
	omega_0_1_1_27_
	beta_0_1_1_28_
	omega_0_1_1_28_
	beta_0_1_1_29_
	omega_0_1_1_29_
	beta_0_1_1_32_
	omega_0_1_1_32_
	beta_0_1_1_33_
	omega_0_1_1_33_
	beta_0_1_1_34_
	omega_0_1_1_34_
	beta_0_1_1_37_
	omega_0_1_1_37_
	beta_0_1_1_38_
	omega_0_1_1_38_
	beta_0_1_1_39_
	omega_0_1_1_39_
	beta_0_1_2_2_
	omega_0_1_2_2_
	beta_0_1_2_3_
	omega_0_1_2_3_
	beta_0_1_2_4_
	omega_0_1_2_4_
	beta_0_1_2_7_
	omega_0_1_2_7_
	beta_0_1_2_8_
	omega_0_1_2_8_
	beta_0_1_2_9_
	omega_0_1_2_9_
	beta_0_1_2_12_
	omega_0_1_2_12_
	beta_0_1_2_13_
	omega_0_1_2_13_
	beta_0_1_2_14_
	omega_0_1_2_14_
	beta_0_1_2_17_
	omega_0_1_2_17_
	beta_0_1_2_18_
	omega_0_1_2_18_
	beta_0_1_2_19_
	omega_0_1_2_19_
	beta_0_1_2_22_
	omega_0_1_2_22_
	beta_0_1_2_23_
	omega_0_1_2_23_
	beta_0_1_2_24_
	omega_0_1_2_24_
	beta_0_1_2_27_
	omega_0_1_2_27_
	beta_0_1_2_28_
	omega_0_1_2_28_
	beta_0_1_2_29_
	omega_0_1_2_29_
	beta_0_1_2_32_
	omega_0_1_2_32_
	beta_0_1_2_33_
	omega_0_1_2_33_
	beta_0_1_2_34_
	omega_0_1_2_34_
	beta_0_1_2_37_
	omega_0_1_2_37_
	beta_0_1_2_38_
	omega_0_1_2_38_
	beta_0_1_2_39_
	omega_0_1_2_39_
	psi_bar_0_1_0_0_
	psi_bar_0_1_0_1_
	psi_bar_0_1_0_2_
	psi_bar_0_1_0_3_
	psi_bar_0_1_0_4_
	psi_bar_0_1_0_5_
	psi_bar_0_1_0_6_
	psi_bar_0_1_0_7_
	psi_bar_0_1_1_0_
	psi_bar_0_1_1_1_
	psi_bar_0_1_1_2_
	psi_bar_0_1_1_3_
	psi_bar_0_1_1_4_
	psi_bar_0_1_1_5_
	psi_bar_0_1_1_6_
	psi_bar_0_1_1_7_
	psi_bar_0_1_2_0_
	psi_bar_0_1_2_1_
	psi_bar_0_1_2_2_
	psi_bar_0_1_2_3_
	psi_bar_0_1_2_4_
	psi_bar_0_1_2_5_
	psi_bar_0_1_2_6_
	psi_bar_0_1_2_7_
	psi_0_1_0_
	psi_0_1_1_
	psi_0_1_2_
	counts_0_1_0_
	counts_0_1_1_
	counts_0_1_2_;

POSITIVE VARIABLES
	Sm_0_1_0_0_
	Sm_0_1_1_1_
	Sm_0_1_2_2_
	Sm_0_1_3_3_
	Sm_1_1_0_0_
	Sm_1_1_1_1_
	Sm_1_1_2_2_
	Sm_1_1_3_3_
	Sm_2_1_0_0_
	Sm_2_1_1_1_
	Sm_2_1_2_2_
	Sm_2_1_3_3_
	Ym_0_1_0_0_
	Ym_0_1_1_1_
	Ym_0_1_2_2_
	Ym_0_1_3_3_
	Ym_1_1_0_0_
	Ym_1_1_1_1_
	Ym_1_1_2_2_
	Ym_1_1_3_3_
	Ym_2_1_0_0_
	Ym_2_1_1_1_
	Ym_2_1_2_2_
	Ym_2_1_3_3_
	W_0_1_0_0_
	W_0_1_0_2_
	W_0_1_1_0_
	W_0_1_1_2_
	W_0_1_2_0_
	W_0_1_2_2_
	Sp_0_1_0_0_
	Sp_0_1_1_1_
	Sp_0_1_2_2_
	Sp_0_1_3_3_
	Sp_1_1_0_0_
	Sp_1_1_1_1_
	Sp_1_1_2_2_
	Sp_1_1_3_3_
	Sp_2_1_0_0_
	Sp_2_1_1_1_
	Sp_2_1_2_2_
	Sp_2_1_3_3_;

VARIABLES
	GAMS_OBJECTIVE
	x_0_0_
	y_0_0_
	theta_0_0_
	x_0_1_
	S_0_0_
	delta_0_0_
	y_0_1_
	theta_0_1_
	Sm_0_1_0_1_
	Sm_0_1_1_0_
	Sp_0_1_0_1_
	Sp_0_1_1_0_
	Ym_0_1_0_1_
	Ym_0_1_1_0_
	Sm_0_1_0_2_
	Sm_0_1_2_0_
	Sp_0_1_0_2_
	Sp_0_1_2_0_
	Ym_0_1_0_2_
	Ym_0_1_2_0_
	Sm_0_1_0_3_
	Sm_0_1_3_0_
	Sp_0_1_0_3_
	Sp_0_1_3_0_
	Ym_0_1_0_3_
	Ym_0_1_3_0_
	Sm_0_1_1_2_
	Sm_0_1_2_1_
	Sp_0_1_1_2_
	Sp_0_1_2_1_
	Ym_0_1_1_2_
	Ym_0_1_2_1_
	Sm_0_1_1_3_
	Sm_0_1_3_1_
	Sp_0_1_1_3_
	Sp_0_1_3_1_
	Ym_0_1_1_3_
	Ym_0_1_3_1_
	Sm_0_1_2_3_
	Sm_0_1_3_2_
	Sp_0_1_2_3_
	Sp_0_1_3_2_
	Ym_0_1_2_3_
	Ym_0_1_3_2_
	Sm_1_1_0_1_
	Sm_1_1_1_0_
	Sp_1_1_0_1_
	Sp_1_1_1_0_
	Ym_1_1_0_1_
	Ym_1_1_1_0_
	Sm_1_1_0_2_
	Sm_1_1_2_0_
	Sp_1_1_0_2_
	Sp_1_1_2_0_
	Ym_1_1_0_2_
	Ym_1_1_2_0_
	Sm_1_1_0_3_
	Sm_1_1_3_0_
	Sp_1_1_0_3_
	Sp_1_1_3_0_
	Ym_1_1_0_3_
	Ym_1_1_3_0_
	Sm_1_1_1_2_
	Sm_1_1_2_1_
	Sp_1_1_1_2_
	Sp_1_1_2_1_
	Ym_1_1_1_2_
	Ym_1_1_2_1_
	Sm_1_1_1_3_
	Sm_1_1_3_1_
	Sp_1_1_1_3_
	Sp_1_1_3_1_
	Ym_1_1_1_3_
	Ym_1_1_3_1_
	Sm_1_1_2_3_
	Sm_1_1_3_2_
	Sp_1_1_2_3_
	Sp_1_1_3_2_
	Ym_1_1_2_3_
	Ym_1_1_3_2_
	Sm_2_1_0_1_
	Sm_2_1_1_0_
	Sp_2_1_0_1_
	Sp_2_1_1_0_
	Ym_2_1_0_1_
	Ym_2_1_1_0_
	Sm_2_1_0_2_
	Sm_2_1_2_0_
	Sp_2_1_0_2_
	Sp_2_1_2_0_
	Ym_2_1_0_2_
	Ym_2_1_2_0_
	Sm_2_1_0_3_
	Sm_2_1_3_0_
	Sp_2_1_0_3_
	Sp_2_1_3_0_
	Ym_2_1_0_3_
	Ym_2_1_3_0_
	Sm_2_1_1_2_
	Sm_2_1_2_1_
	Sp_2_1_1_2_
	Sp_2_1_2_1_
	Ym_2_1_1_2_
	Ym_2_1_2_1_
	Sm_2_1_1_3_
	Sm_2_1_3_1_
	Sp_2_1_1_3_
	Sp_2_1_3_1_
	Ym_2_1_1_3_
	Ym_2_1_3_1_
	Sm_2_1_2_3_
	Sm_2_1_3_2_
	Sp_2_1_2_3_
	Sp_2_1_3_2_
	Ym_2_1_2_3_
	Ym_2_1_3_2_
	q_0_1_0_
	c2t_0_1_0_
	s2t_0_1_0_
	ecc_0_1_0_
	W_0_1_0_1_
	q_0_1_1_
	c2t_0_1_1_
	s2t_0_1_1_
	ecc_0_1_1_
	W_0_1_1_1_
	q_0_1_2_
	c2t_0_1_2_
	s2t_0_1_2_
	ecc_0_1_2_
	W_0_1_2_1_;


c02_1_.. x_0_0_ =e= 249.86254703257995 ;
c02_2_.. y_0_0_ =e= 43.15838042371667 ;
c02_3_.. theta_0_0_ =e= 0.07523099977983827 ;
c03_x_0_0_.. x_0_1_ - (x_0_0_ + S_0_0_*(1 + 0.5*delta_0_0_*(0.5*delta_0_0_)*((-0.16666666666666666) + 0.5*delta_0_0_*(0.5*delta_0_0_)*(0.008333333333333333 + 0.5*delta_0_0_*(0.5*delta_0_0_)*(-0.0001984126984126984))))*cos(theta_0_0_ + 0.5*delta_0_0_)) =e= 0 ;
c04_y_0_0_.. y_0_1_ - (y_0_0_ + S_0_0_*(1 + 0.5*delta_0_0_*(0.5*delta_0_0_)*((-0.16666666666666666) + 0.5*delta_0_0_*(0.5*delta_0_0_)*(0.008333333333333333 + 0.5*delta_0_0_*(0.5*delta_0_0_)*(-0.0001984126984126984))))*sin(theta_0_0_ + 0.5*delta_0_0_)) =e= 0 ;
c05_heading_0_0_.. theta_0_1_ - (theta_0_0_ + delta_0_0_) =e= 0 ;
c08_face_1__hi.. 0 - (0 - y_0_1_ + 130) =l= 0 ;
c08_face_2__hi.. 0 - (x_0_1_ + 0 + (-190)) =l= 0 ;
c08_face_3__hi.. (-284.84001957628334)*mu_0_1_2_ - (0 + y_0_1_ + (-290)) =l= 0 ;
c08_face_4__hi.. (-227.86094703257993)*mu_0_1_3_ - (-x_0_1_ + 0 + 60) =l= 0 ;
c08_face_5__hi.. (-50)*mu_0_1_4_ - (0 + 0 + 100 + (-150)) =l= 0 ;
c08_face_6__hi.. 0 - (0 - y_0_1_ + 150) =l= 0 ;
c08_face_7__hi.. (-188.13585296742005)*mu_0_1_6_ - (x_0_1_ + 0 + (-400)) =l= 0 ;
c08_face_8__hi.. (-294.84001957628334)*mu_0_1_7_ - (0 + y_0_1_ + (-300)) =l= 0 ;
c08_face_9__hi.. (-27.860947032579929)*mu_0_1_8_ - (-x_0_1_ + 0 + 260) =l= 0 ;
c08_face_10__hi.. (-50)*mu_0_1_9_ - (0 + 0 + 100 + (-150)) =l= 0 ;
c08_face_11__hi.. 0 - (0 - y_0_1_ + 120) =l= 0 ;
c08_face_12__hi.. (-358.13585296742008)*mu_0_1_11_ - (x_0_1_ + 0 + (-570)) =l= 0 ;
c08_face_13__hi.. (-284.84001957628334)*mu_0_1_12_ - (0 + y_0_1_ + (-290)) =l= 0 ;
c08_face_14__hi.. 0 - (-x_0_1_ + 0 + 470) =l= 0 ;
c08_face_15__hi.. (-50)*mu_0_1_14_ - (0 + 0 + 100 + (-150)) =l= 0 ;
c08_face_16__hi.. 0 - (0 - y_0_1_ + 140) =l= 0 ;
c08_face_17__hi.. (-578.13585296742008)*mu_0_1_16_ - (x_0_1_ + 0 + (-790)) =l= 0 ;
c08_face_18__hi.. (-304.84001957628334)*mu_0_1_17_ - (0 + y_0_1_ + (-310)) =l= 0 ;
c08_face_19__hi.. 0 - (-x_0_1_ + 0 + 650) =l= 0 ;
c08_face_20__hi.. (-50)*mu_0_1_19_ - (0 + 0 + 100 + (-150)) =l= 0 ;
c08_face_21__hi.. 0 - (0 - y_0_1_ + 430) =l= 0 ;
c08_face_22__hi.. 0 - (x_0_1_ + 0 + (-200)) =l= 0 ;
c08_face_23__hi.. (-594.8400195762833)*mu_0_1_22_ - (0 + y_0_1_ + (-600)) =l= 0 ;
c08_face_24__hi.. (-217.86094703257993)*mu_0_1_23_ - (-x_0_1_ + 0 + 70) =l= 0 ;
c08_face_25__hi.. (-50)*mu_0_1_24_ - (0 + 0 + 100 + (-150)) =l= 0 ;
c08_face_26__hi.. 0 - (0 - y_0_1_ + 440) =l= 0 ;
c08_face_27__hi.. (-178.13585296742005)*mu_0_1_26_ - (x_0_1_ + 0 + (-390)) =l= 0 ;
c08_face_28__hi.. (-584.8400195762833)*mu_0_1_27_ - (0 + y_0_1_ + (-590)) =l= 0 ;
c08_face_29__hi.. (-17.860947032579929)*mu_0_1_28_ - (-x_0_1_ + 0 + 270) =l= 0 ;
c08_face_30__hi.. (-50)*mu_0_1_29_ - (0 + 0 + 100 + (-150)) =l= 0 ;
c08_face_31__hi.. 0 - (0 - y_0_1_ + 450) =l= 0 ;
c08_face_32__hi.. (-348.13585296742008)*mu_0_1_31_ - (x_0_1_ + 0 + (-560)) =l= 0 ;
c08_face_33__hi.. (-604.8400195762833)*mu_0_1_32_ - (0 + y_0_1_ + (-610)) =l= 0 ;
c08_face_34__hi.. 0 - (-x_0_1_ + 0 + 460) =l= 0 ;
c08_face_35__hi.. (-50)*mu_0_1_34_ - (0 + 0 + 100 + (-150)) =l= 0 ;
c08_face_36__hi.. 0 - (0 - y_0_1_ + 430) =l= 0 ;
c08_face_37__hi.. (-568.13585296742008)*mu_0_1_36_ - (x_0_1_ + 0 + (-780)) =l= 0 ;
c08_face_38__hi.. (-584.8400195762833)*mu_0_1_37_ - (0 + y_0_1_ + (-590)) =l= 0 ;
c08_face_39__hi.. 0 - (-x_0_1_ + 0 + 650) =l= 0 ;
c08_face_40__hi.. (-50)*mu_0_1_39_ - (0 + 0 + 100 + (-150)) =l= 0 ;
c09_outside_1__hi.. mu_0_1_0_ + mu_0_1_1_ + mu_0_1_2_ + mu_0_1_3_ + mu_0_1_4_ =l= 4 ;
c09_outside_2__hi.. mu_0_1_5_ + mu_0_1_6_ + mu_0_1_7_ + mu_0_1_8_ + mu_0_1_9_ =l= 4 ;
c09_outside_3__hi.. mu_0_1_10_ + mu_0_1_11_ + mu_0_1_12_ + mu_0_1_13_ + mu_0_1_14_ =l= 4 ;
c09_outside_4__hi.. mu_0_1_15_ + mu_0_1_16_ + mu_0_1_17_ + mu_0_1_18_ + mu_0_1_19_ =l= 4 ;
c09_outside_5__hi.. mu_0_1_20_ + mu_0_1_21_ + mu_0_1_22_ + mu_0_1_23_ + mu_0_1_24_ =l= 4 ;
c09_outside_6__hi.. mu_0_1_25_ + mu_0_1_26_ + mu_0_1_27_ + mu_0_1_28_ + mu_0_1_29_ =l= 4 ;
c09_outside_7__hi.. mu_0_1_30_ + mu_0_1_31_ + mu_0_1_32_ + mu_0_1_33_ + mu_0_1_34_ =l= 4 ;
c09_outside_8__hi.. mu_0_1_35_ + mu_0_1_36_ + mu_0_1_37_ + mu_0_1_38_ + mu_0_1_39_ =l= 4 ;
c15_1__hi.. - (1 - phi_bar_0_1_0_2_0_)*0 - (0 + 0 + 2939044.5938348006) =l= 0 ;
c15_2__hi.. - (1 - phi_bar_0_1_0_2_1_)*2152879.3061025376 - (33912.05300578616*x_0_1_ + 25638.61749768661*y_0_1_ + (-9469922.254676284)) =l= 0 ;
c15_3__hi.. - (1 - phi_bar_0_1_0_2_2_)*4084858.0848201243 - (0 + 19500*y_0_1_ + (-2939044.5938348006) + (-1246433.1092477993)) =l= 0 ;
c15_4__hi.. - (1 - phi_bar_0_1_0_2_3_)*2036656.9810011033 - ((-33912.05300578616)*x_0_1_ + (-6138.6174976866096)*y_0_1_ + 8223489.145428486) =l= 0 ;
c15_5__hi.. - (1 - phi_bar_0_1_0_3_0_)*0 - (0 + 0 + 2734785.8664199049) =l= 0 ;
c15_6__hi.. - (1 - phi_bar_0_1_0_3_1_)*1695440.0352546005 - (9912.053005786159*x_0_1_ + 25638.61749768661*y_0_1_ + (-3927743.4550464284)) =l= 0 ;
c15_7__hi.. - (1 - phi_bar_0_1_0_3_2_)*4101269.795571966 - ((-24000)*x_0_1_ + 0 + (-2734785.8664199049) + 5542178.7996298568) =l= 0 ;
c15_8__hi.. - (1 - phi_bar_0_1_0_3_3_)*2372781.09001578 - ((-33912.05300578616)*x_0_1_ + (-25638.61749768661)*y_0_1_ + 9469922.254676284) =l= 0 ;
c15_9__hi.. - (1 - phi_bar_0_1_0_4_0_)*2004858.0848201246 - (0 + 19500*y_0_1_ + (-859044.5938348006) + (-1246433.1092477993)) =l= 0 ;
c15_10__hi.. - (1 - phi_bar_0_1_0_4_1_)*2021269.795571966 - ((-24000)*x_0_1_ + 0 + (-654785.8664199047) + 5542178.7996298568) =l= 0 ;
c15_11__hi.. - (1 - phi_bar_0_1_0_4_2_)*0 - (0 + (-19500)*y_0_1_ + 2939044.5938348006 + 1246433.1092477993) =l= 0 ;
c15_12__hi.. - (1 - phi_bar_0_1_0_4_3_)*0 - (24000*x_0_1_ + 0 + 2734785.8664199049 + (-5542178.7996298568)) =l= 0 ;
c15_13__hi.. - (1 - phi_bar_0_1_0_6_0_)*0 - (0 + 0 + 2536138.250231339) =l= 0 ;
c15_14__hi.. - (1 - phi_bar_0_1_0_6_1_)*1112110.1978591904 - (35412.05300578616*x_0_1_ + (-25361.38250231339)*y_0_1_ + (-6556406.4516204465)) =l= 0 ;
c15_15__hi.. - (1 - phi_bar_0_1_0_6_2_)*2964987.566651281 - (22500*x_0_1_ + 0 + (-2536138.250231339) + (-5195792.624652991)) =l= 0 ;
c15_16__hi.. - (1 - phi_bar_0_1_0_6_3_)*2225397.742182691 - ((-12912.05300578616)*x_0_1_ + 25361.38250231339*y_0_1_ + 1360613.826967455) =l= 0 ;
c15_17__hi.. - (1 - phi_bar_0_1_0_7_0_)*0 - (0 + 0 + 3305124.947206708) =l= 0 ;
c15_18__hi.. - (1 - phi_bar_0_1_0_7_1_)*750130.3881510775 - (35412.05300578616*x_0_1_ + (-4361.38250231339)*y_0_1_ + (-7898719.030810384)) =l= 0 ;
c15_19__hi.. - (1 - phi_bar_0_1_0_7_2_)*4539077.9374985946 - (0 + 21000*y_0_1_ + (-3305124.947206708) + (-1342312.5791899376)) =l= 0 ;
c15_20__hi.. - (1 - phi_bar_0_1_0_7_3_)*3506476.42576275 - ((-35412.05300578616)*x_0_1_ + 25361.38250231339*y_0_1_ + 6556406.4516204465) =l= 0 ;
c15_21__hi.. - (1 - phi_bar_0_1_0_9_0_)*2439077.9374985956 - (0 + 21000*y_0_1_ + (-1205124.9472067081) + (-1342312.5791899376)) =l= 0 ;
c15_22__hi.. - (1 - phi_bar_0_1_0_9_1_)*0 - ((-22500)*x_0_1_ + 0 + 2536138.250231339 + 5195792.624652991) =l= 0 ;
c15_23__hi.. - (1 - phi_bar_0_1_0_9_2_)*0 - (0 + (-21000)*y_0_1_ + 3305124.947206708 + 1342312.5791899376) =l= 0 ;
c15_24__hi.. - (1 - phi_bar_0_1_0_9_3_)*864987.56665128097 - (22500*x_0_1_ + 0 + (-436138.250231339) + (-5195792.624652991)) =l= 0 ;
c15_25__hi.. - (1 - phi_bar_0_1_0_11_0_)*0 - (0 + 0 + 5764290.0169288516) =l= 0 ;
c15_26__hi.. - (1 - phi_bar_0_1_0_11_1_)*1523067.1552196159 - (33912.05300578616*x_0_1_ + (-50861.38250231339)*y_0_1_ + (-4580069.2876272267)) =l= 0 ;
c15_27__hi.. - (1 - phi_bar_0_1_0_11_2_)*6250319.242204785 - (25500*x_0_1_ + 0 + (-5764290.0169288516) + (-5888564.9746067235)) =l= 0 ;
c15_28__hi.. - (1 - phi_bar_0_1_0_11_3_)*3467553.4936782578 - ((-8412.053005786159)*x_0_1_ + 50861.38250231339*y_0_1_ + (-1308495.6869794959)) =l= 0 ;
c15_29__hi.. - (1 - phi_bar_0_1_0_12_0_)*0 - (0 + 0 + 2260803.5337190772) =l= 0 ;
c15_30__hi.. - (1 - phi_bar_0_1_0_12_1_)*1264510.1482852502 - (33912.05300578616*x_0_1_ + (-35861.38250231339)*y_0_1_ + (-5538863.987048611)) =l= 0 ;
c15_31__hi.. - (1 - phi_bar_0_1_0_12_2_)*3142198.526784711 - (0 + 15000*y_0_1_ + (-2260803.5337190772) + (-958794.699421384)) =l= 0 ;
c15_32__hi.. - (1 - phi_bar_0_1_0_12_3_)*4919442.6684023226 - ((-33912.05300578616)*x_0_1_ + 50861.38250231339*y_0_1_ + 4580069.2876272267) =l= 0 ;
c15_33__hi.. - (1 - phi_bar_0_1_0_14_0_)*1442198.5267847113 - (0 + 15000*y_0_1_ + (-560803.5337190773) + (-958794.699421384)) =l= 0 ;
c15_34__hi.. - (1 - phi_bar_0_1_0_14_1_)*0 - ((-25500)*x_0_1_ + 0 + 5764290.0169288516 + 5888564.9746067235) =l= 0 ;
c15_35__hi.. - (1 - phi_bar_0_1_0_14_2_)*0 - (0 + (-15000)*y_0_1_ + 2260803.5337190772 + 958794.699421384) =l= 0 ;
c15_36__hi.. - (1 - phi_bar_0_1_0_14_3_)*4550319.242204785 - (25500*x_0_1_ + 0 + (-4064290.0169288516) + (-5888564.9746067235)) =l= 0 ;
c15_37__hi.. - (1 - phi_bar_0_1_0_16_0_)*0 - (0 + 0 + 9504290.016928851) =l= 0 ;
c15_38__hi.. - (1 - phi_bar_0_1_0_16_1_)*2149072.479331214 - (36912.05300578616*x_0_1_ + (-83861.38250231338)*y_0_1_ + (-3163493.298853915)) =l= 0 ;
c15_39__hi.. - (1 - phi_bar_0_1_0_16_2_)*9990319.242204785 - (25500*x_0_1_ + 0 + (-9504290.016928851) + (-5888564.9746067235)) =l= 0 ;
c15_40__hi.. - (1 - phi_bar_0_1_0_16_3_)*5577432.96956666 - ((-11412.05300578616)*x_0_1_ + 83861.38250231338*y_0_1_ + (-2725071.6757528083)) =l= 0 ;
c15_41__hi.. - (1 - phi_bar_0_1_0_17_0_)*0 - (0 + 0 + 3445124.947206708) =l= 0 ;
c15_42__hi.. - (1 - phi_bar_0_1_0_17_1_)*1787092.669623102 - (36912.05300578616*x_0_1_ + (-62861.38250231339)*y_0_1_ + (-4505805.8780438527)) =l= 0 ;
c15_43__hi.. - (1 - phi_bar_0_1_0_17_2_)*4679077.9374985946 - (0 + 21000*y_0_1_ + (-3445124.947206708) + (-1342312.5791899376)) =l= 0 ;
c15_44__hi.. - (1 - phi_bar_0_1_0_17_3_)*7029322.1442907248 - ((-36912.05300578616)*x_0_1_ + 83861.38250231338*y_0_1_ + 3163493.298853915) =l= 0 ;
c15_45__hi.. - (1 - phi_bar_0_1_0_19_0_)*2299077.9374985956 - (0 + 21000*y_0_1_ + (-1065124.9472067081) + (-1342312.5791899376)) =l= 0 ;
c15_46__hi.. - (1 - phi_bar_0_1_0_19_1_)*0 - ((-25500)*x_0_1_ + 0 + 9504290.016928851 + 5888564.9746067235) =l= 0 ;
c15_47__hi.. - (1 - phi_bar_0_1_0_19_2_)*0 - (0 + (-21000)*y_0_1_ + 3445124.947206708 + 1342312.5791899376) =l= 0 ;
c15_48__hi.. - (1 - phi_bar_0_1_0_19_3_)*7610319.242204785 - (25500*x_0_1_ + 0 + (-7124290.0169288507) + (-5888564.9746067235)) =l= 0 ;
c15_49__hi.. - (1 - phi_bar_0_1_0_22_0_)*0 - (0 + 0 + 6969044.5938348016) =l= 0 ;
c15_50__hi.. - (1 - phi_bar_0_1_0_22_1_)*2951028.3940638527 - (80412.05300578616*x_0_1_ + 24138.61749768661*y_0_1_ + (-20112014.209016994)) =l= 0 ;
c15_51__hi.. - (1 - phi_bar_0_1_0_22_2_)*8114858.084820125 - (0 + 19500*y_0_1_ + (-6969044.5938348016) + (-1246433.1092477993)) =l= 0 ;
c15_52__hi.. - (1 - phi_bar_0_1_0_22_3_)*4658363.893039785 - ((-80412.05300578616)*x_0_1_ + (-4638.6174976866096)*y_0_1_ + 18865581.099769197) =l= 0 ;
c15_53__hi.. - (1 - phi_bar_0_1_0_23_0_)*0 - (0 + 0 + 2735709.9830711484) =l= 0 ;
c15_54__hi.. - (1 - phi_bar_0_1_0_23_1_)*2464999.1687879227 - (54912.05300578616*x_0_1_ + 24138.61749768661*y_0_1_ + (-14223449.234410273)) =l= 0 ;
c15_55__hi.. - (1 - phi_bar_0_1_0_23_2_)*4187599.157795213 - ((-25500)*x_0_1_ + 0 + (-2735709.9830711484) + 5888564.9746067235) =l= 0 ;
c15_56__hi.. - (1 - phi_bar_0_1_0_23_3_)*4994488.002054464 - ((-80412.05300578616)*x_0_1_ + (-24138.61749768661)*y_0_1_ + 20112014.209016994) =l= 0 ;
c15_57__hi.. - (1 - phi_bar_0_1_0_24_0_)*5904858.084820124 - (0 + 19500*y_0_1_ + (-4759044.5938348006) + (-1246433.1092477993)) =l= 0 ;
c15_58__hi.. - (1 - phi_bar_0_1_0_24_1_)*1977599.1577952132 - ((-25500)*x_0_1_ + 0 + (-525709.9830711486) + 5888564.9746067235) =l= 0 ;
c15_59__hi.. - (1 - phi_bar_0_1_0_24_2_)*0 - (0 + (-19500)*y_0_1_ + 6969044.5938348016 + 1246433.1092477993) =l= 0 ;
c15_60__hi.. - (1 - phi_bar_0_1_0_24_3_)*0 - (25500*x_0_1_ + 0 + 2735709.9830711484 + (-5888564.9746067235)) =l= 0 ;
c15_61__hi.. - (1 - phi_bar_0_1_0_26_0_)*0 - (0 + 0 + 2386138.250231339) =l= 0 ;
c15_62__hi.. - (1 - phi_bar_0_1_0_26_1_)*1915363.1755776405 - (78912.05300578616*x_0_1_ + (-23861.38250231339)*y_0_1_ + (-16697484.9958917)) =l= 0 ;
c15_63__hi.. - (1 - phi_bar_0_1_0_26_2_)*2814987.566651281 - (22500*x_0_1_ + 0 + (-2386138.250231339) + (-5195792.624652991)) =l= 0 ;
c15_64__hi.. - (1 - phi_bar_0_1_0_26_3_)*4614010.36446424 - ((-56412.05300578616)*x_0_1_ + 23861.38250231339*y_0_1_ + 11501692.371238708) =l= 0 ;
c15_65__hi.. - (1 - phi_bar_0_1_0_27_0_)*0 - (0 + 0 + 6312964.2404628936) =l= 0 ;
c15_66__hi.. - (1 - phi_bar_0_1_0_27_1_)*1605094.7672564015 - (78912.05300578616*x_0_1_ + (-5861.38250231339)*y_0_1_ + (-17848038.63519736)) =l= 0 ;
c15_67__hi.. - (1 - phi_bar_0_1_0_27_2_)*7370638.232141654 - (0 + 18000*y_0_1_ + (-6312964.2404628936) + (-1150553.6393056607)) =l= 0 ;
c15_68__hi.. - (1 - phi_bar_0_1_0_27_3_)*5895089.048044296 - ((-78912.05300578616)*x_0_1_ + 23861.38250231339*y_0_1_ + 16697484.9958917) =l= 0 ;
c15_69__hi.. - (1 - phi_bar_0_1_0_29_0_)*5570638.232141654 - (0 + 18000*y_0_1_ + (-4512964.2404628936) + (-1150553.6393056607)) =l= 0 ;
c15_70__hi.. - (1 - phi_bar_0_1_0_29_1_)*0 - ((-22500)*x_0_1_ + 0 + 2386138.250231339 + 5195792.624652991) =l= 0 ;
c15_71__hi.. - (1 - phi_bar_0_1_0_29_2_)*0 - (0 + (-18000)*y_0_1_ + 6312964.2404628936 + 1150553.6393056607) =l= 0 ;
c15_72__hi.. - (1 - phi_bar_0_1_0_29_3_)*1014987.566651281 - (22500*x_0_1_ + 0 + (-586138.250231339) + (-5195792.624652991)) =l= 0 ;
c15_73__hi.. - (1 - phi_bar_0_1_0_31_0_)*0 - (0 + 0 + 5265214.133580095) =l= 0 ;
c15_74__hi.. - (1 - phi_bar_0_1_0_31_1_)*2412089.9962220564 - (81912.05300578616*x_0_1_ + (-49361.38250231339)*y_0_1_ + (-15760306.35682908)) =l= 0 ;
c15_75__hi.. - (1 - phi_bar_0_1_0_31_2_)*5722653.404428033 - (24000*x_0_1_ + 0 + (-5265214.133580095) + (-5542178.7996298568)) =l= 0 ;
c15_76__hi.. - (1 - phi_bar_0_1_0_31_3_)*6197787.0982478205 - ((-57912.05300578616)*x_0_1_ + 49361.38250231339*y_0_1_ + 10218127.557199223) =l= 0 ;
c15_77__hi.. - (1 - phi_bar_0_1_0_32_0_)*0 - (0 + 0 + 5460803.5337190768) =l= 0 ;
c15_78__hi.. - (1 - phi_bar_0_1_0_32_1_)*2153532.989287691 - (81912.05300578616*x_0_1_ + (-34361.38250231339)*y_0_1_ + (-16719101.056250464)) =l= 0 ;
c15_79__hi.. - (1 - phi_bar_0_1_0_32_2_)*6342198.5267847106 - (0 + 15000*y_0_1_ + (-5460803.5337190768) + (-958794.699421384)) =l= 0 ;
c15_80__hi.. - (1 - phi_bar_0_1_0_32_3_)*7564271.0273998827 - ((-81912.05300578616)*x_0_1_ + 49361.38250231339*y_0_1_ + 15760306.35682908) =l= 0 ;
c15_81__hi.. - (1 - phi_bar_0_1_0_34_0_)*4742198.5267847106 - (0 + 15000*y_0_1_ + (-3860803.5337190768) + (-958794.699421384)) =l= 0 ;
c15_82__hi.. - (1 - phi_bar_0_1_0_34_1_)*0 - ((-24000)*x_0_1_ + 0 + 5265214.133580095 + 5542178.7996298568) =l= 0 ;
c15_83__hi.. - (1 - phi_bar_0_1_0_34_2_)*0 - (0 + (-15000)*y_0_1_ + 5460803.5337190768 + 958794.699421384) =l= 0 ;
c15_84__hi.. - (1 - phi_bar_0_1_0_34_3_)*4122653.404428033 - (24000*x_0_1_ + 0 + (-3665214.133580095) + (-5542178.7996298568)) =l= 0 ;
c15_85__hi.. - (1 - phi_bar_0_1_0_36_0_)*0 - (0 + 0 + 8785214.133580096) =l= 0 ;
c15_86__hi.. - (1 - phi_bar_0_1_0_36_1_)*2923735.5026216675 - (78912.05300578616*x_0_1_ + (-82361.38250231338)*y_0_1_ + (-12958185.668148302)) =l= 0 ;
c15_87__hi.. - (1 - phi_bar_0_1_0_36_2_)*9242653.404428033 - (24000*x_0_1_ + 0 + (-8785214.133580096) + (-5542178.7996298568)) =l= 0 ;
c15_88__hi.. - (1 - phi_bar_0_1_0_36_3_)*7966045.5918482067 - ((-54912.05300578616)*x_0_1_ + 82361.38250231338*y_0_1_ + 7416006.8685184466) =l= 0 ;
c15_89__hi.. - (1 - phi_bar_0_1_0_37_0_)*0 - (0 + 0 + 6839044.5938348016) =l= 0 ;
c15_90__hi.. - (1 - phi_bar_0_1_0_37_1_)*2587611.3936069943 - (78912.05300578616*x_0_1_ + (-62861.38250231339)*y_0_1_ + (-14204618.777396102)) =l= 0 ;
c15_91__hi.. - (1 - phi_bar_0_1_0_37_2_)*7984858.084820125 - (0 + 19500*y_0_1_ + (-6839044.5938348016) + (-1246433.1092477993)) =l= 0 ;
c15_92__hi.. - (1 - phi_bar_0_1_0_37_3_)*9332529.521000269 - ((-78912.05300578616)*x_0_1_ + 82361.38250231338*y_0_1_ + 12958185.668148302) =l= 0 ;
c15_93__hi.. - (1 - phi_bar_0_1_0_39_0_)*5904858.084820124 - (0 + 19500*y_0_1_ + (-4759044.5938348006) + (-1246433.1092477993)) =l= 0 ;
c15_94__hi.. - (1 - phi_bar_0_1_0_39_1_)*0 - ((-24000)*x_0_1_ + 0 + 8785214.133580096 + 5542178.7996298568) =l= 0 ;
c15_95__hi.. - (1 - phi_bar_0_1_0_39_2_)*0 - (0 + (-19500)*y_0_1_ + 6839044.5938348016 + 1246433.1092477993) =l= 0 ;
c15_96__hi.. - (1 - phi_bar_0_1_0_39_3_)*7162653.404428033 - (24000*x_0_1_ + 0 + (-6705214.133580096) + (-5542178.7996298568)) =l= 0 ;
c15_97__hi.. - (1 - phi_bar_0_1_1_2_0_)*0 - (0 + 0 + 2417294.5254975646) =l= 0 ;
c15_98__hi.. - (1 - phi_bar_0_1_1_2_1_)*29790060.770280894 - (27891.859909587285*x_0_1_ + 119455.94700919506*y_0_1_ + (-36315736.227241799)) =l= 0 ;
c15_99__hi.. - (1 - phi_bar_0_1_1_2_2_)*4345733.118988742 - (0 + 19500*y_0_1_ + (-2417294.5254975646) + (-2029058.2117536527)) =l= 0 ;
c15_100__hi.. - (1 - phi_bar_0_1_1_2_3_)*0 - ((-27891.859909587285)*x_0_1_ + (-99955.94700919506)*y_0_1_ + 34286678.015488148) =l= 0 ;
c15_101__hi.. - (1 - phi_bar_0_1_1_3_0_)*0 - (0 + 0 + 12741967.680980807) =l= 0 ;
c15_102__hi.. - (1 - phi_bar_0_1_1_3_1_)*14321848.777591608 - (3891.8599095872869*x_0_1_ + 119455.94700919506*y_0_1_ + (-15762784.705770595)) =l= 0 ;
c15_103__hi.. - (1 - phi_bar_0_1_1_3_2_)*0 - ((-24000)*x_0_1_ + 0 + (-12741967.680980807) + 20552951.52147121) =l= 0 ;
c15_104__hi.. - (1 - phi_bar_0_1_1_3_3_)*0 - ((-27891.859909587285)*x_0_1_ + (-119455.94700919506)*y_0_1_ + 36315736.227241799) =l= 0 ;
c15_105__hi.. - (1 - phi_bar_0_1_1_4_0_)*2265733.118988742 - (0 + 19500*y_0_1_ + (-337294.5254975648) + (-2029058.2117536527)) =l= 0 ;
c15_106__hi.. - (1 - phi_bar_0_1_1_4_1_)*0 - ((-24000)*x_0_1_ + 0 + (-10661967.680980807) + 20552951.52147121) =l= 0 ;
c15_107__hi.. - (1 - phi_bar_0_1_1_4_2_)*0 - (0 + (-19500)*y_0_1_ + 2417294.5254975646 + 2029058.2117536527) =l= 0 ;
c15_108__hi.. - (1 - phi_bar_0_1_1_4_3_)*2726244.3117084838 - (24000*x_0_1_ + 0 + 12741967.680980807 + (-20552951.52147121)) =l= 0 ;
c15_109__hi.. - (1 - phi_bar_0_1_1_7_0_)*0 - (0 + 0 + 2743240.2582281465) =l= 0 ;
c15_110__hi.. - (1 - phi_bar_0_1_1_7_1_)*27789995.41445294 - (29391.859909587285*x_0_1_ + 89455.94700919506*y_0_1_ + (-34478667.679251216)) =l= 0 ;
c15_111__hi.. - (1 - phi_bar_0_1_1_7_2_)*4820020.2819878757 - (0 + 21000*y_0_1_ + (-2743240.2582281465) + (-2185139.6126577798)) =l= 0 ;
c15_112__hi.. - (1 - phi_bar_0_1_1_7_3_)*0 - ((-29391.859909587285)*x_0_1_ + (-68455.94700919506)*y_0_1_ + 32293528.066593435) =l= 0 ;
c15_113__hi.. - (1 - phi_bar_0_1_1_8_0_)*0 - (0 + 0 + 8945594.700919507) =l= 0 ;
c15_114__hi.. - (1 - phi_bar_0_1_1_8_1_)*13288546.671306727 - (6891.8599095872869*x_0_1_ + 89455.94700919506*y_0_1_ + (-15210275.627871955)) =l= 0 ;
c15_115__hi.. - (1 - phi_bar_0_1_1_8_2_)*0 - ((-22500)*x_0_1_ + 0 + (-8945594.700919507) + 19268392.05137926) =l= 0 ;
c15_116__hi.. - (1 - phi_bar_0_1_1_8_3_)*0 - ((-29391.859909587285)*x_0_1_ + (-89455.94700919506)*y_0_1_ + 34478667.679251216) =l= 0 ;
c15_117__hi.. - (1 - phi_bar_0_1_1_9_0_)*2720020.281987876 - (0 + 21000*y_0_1_ + (-643240.2582281467) + (-2185139.6126577798)) =l= 0 ;
c15_118__hi.. - (1 - phi_bar_0_1_1_9_1_)*0 - ((-22500)*x_0_1_ + 0 + (-6845594.700919506) + 19268392.05137926) =l= 0 ;
c15_119__hi.. - (1 - phi_bar_0_1_1_9_2_)*0 - (0 + (-21000)*y_0_1_ + 2743240.2582281465 + 2185139.6126577798) =l= 0 ;
c15_120__hi.. - (1 - phi_bar_0_1_1_9_3_)*5555854.0422267038 - (22500*x_0_1_ + 0 + 8945594.700919507 + (-19268392.05137926)) =l= 0 ;
c15_121__hi.. - (1 - phi_bar_0_1_1_12_0_)*0 - (0 + 0 + 1859457.3273058191) =l= 0 ;
c15_122__hi.. - (1 - phi_bar_0_1_1_12_1_)*23708062.129270263 - (27891.859909587285*x_0_1_ + 57955.947009195064*y_0_1_ + (-29916398.79017259)) =l= 0 ;
c15_123__hi.. - (1 - phi_bar_0_1_1_12_2_)*3342871.6299913405 - (0 + 15000*y_0_1_ + (-1859457.3273058191) + (-1560814.0090412714)) =l= 0 ;
c15_124__hi.. - (1 - phi_bar_0_1_1_12_3_)*0 - ((-27891.859909587285)*x_0_1_ + (-42955.947009195064)*y_0_1_ + 28355584.78113132) =l= 0 ;
c15_125__hi.. - (1 - phi_bar_0_1_1_13_0_)*0 - (0 + 0 + 6568340.661042105) =l= 0 ;
c15_126__hi.. - (1 - phi_bar_0_1_1_13_1_)*7273086.88703789 - (2391.8599095872869*x_0_1_ + 57955.947009195064*y_0_1_ + (-8078887.7986094318)) =l= 0 ;
c15_127__hi.. - (1 - phi_bar_0_1_1_13_2_)*0 - ((-25500)*x_0_1_ + 0 + (-6568340.661042105) + 21837510.99156316) =l= 0 ;
c15_128__hi.. - (1 - phi_bar_0_1_1_13_3_)*0 - ((-27891.859909587285)*x_0_1_ + (-57955.947009195064)*y_0_1_ + 29916398.79017259) =l= 0 ;
c15_129__hi.. - (1 - phi_bar_0_1_1_14_0_)*1642871.6299913405 - (0 + 15000*y_0_1_ + (-159457.32730581914) + (-1560814.0090412714)) =l= 0 ;
c15_130__hi.. - (1 - phi_bar_0_1_1_14_1_)*0 - ((-25500)*x_0_1_ + 0 + (-4868340.661042105) + 21837510.99156316) =l= 0 ;
c15_131__hi.. - (1 - phi_bar_0_1_1_14_2_)*0 - (0 + (-15000)*y_0_1_ + 1859457.3273058191 + 1560814.0090412714) =l= 0 ;
c15_132__hi.. - (1 - phi_bar_0_1_1_14_3_)*9866634.581190265 - (25500*x_0_1_ + 0 + 6568340.661042105 + (-21837510.99156316)) =l= 0 ;
c15_133__hi.. - (1 - phi_bar_0_1_1_17_0_)*0 - (0 + 0 + 2883240.2582281465) =l= 0 ;
c15_134__hi.. - (1 - phi_bar_0_1_1_17_1_)*22971442.88352248 - (30891.859909587285*x_0_1_ + 30955.947009195064*y_0_1_ + (-29676052.5140822)) =l= 0 ;
c15_135__hi.. - (1 - phi_bar_0_1_1_17_2_)*4960020.2819878757 - (0 + 21000*y_0_1_ + (-2883240.2582281465) + (-2185139.6126577798)) =l= 0 ;
c15_136__hi.. - (1 - phi_bar_0_1_1_17_3_)*0 - ((-30891.859909587285)*x_0_1_ + (-9955.947009195064)*y_0_1_ + 27490912.901424423) =l= 0 ;
c15_137__hi.. - (1 - phi_bar_0_1_1_18_0_)*0 - (0 + 0 + 3508340.6610421049) =l= 0 ;
c15_138__hi.. - (1 - phi_bar_0_1_1_18_1_)*6536467.641290114 - (5391.8599095872869*x_0_1_ + 30955.947009195064*y_0_1_ + (-7838541.5225190455)) =l= 0 ;
c15_139__hi.. - (1 - phi_bar_0_1_1_18_2_)*0 - ((-25500)*x_0_1_ + 0 + (-3508340.6610421049) + 21837510.99156316) =l= 0 ;
c15_140__hi.. - (1 - phi_bar_0_1_1_18_3_)*0 - ((-30891.859909587285)*x_0_1_ + (-30955.947009195064)*y_0_1_ + 29676052.5140822) =l= 0 ;
c15_141__hi.. - (1 - phi_bar_0_1_1_19_0_)*2580020.2819878766 - (0 + 21000*y_0_1_ + (-503240.25822814676) + (-2185139.6126577798)) =l= 0 ;
c15_142__hi.. - (1 - phi_bar_0_1_1_19_1_)*0 - ((-25500)*x_0_1_ + 0 + (-1128340.6610421049) + 21837510.99156316) =l= 0 ;
c15_143__hi.. - (1 - phi_bar_0_1_1_19_2_)*0 - (0 + (-21000)*y_0_1_ + 2883240.2582281465 + 2185139.6126577798) =l= 0 ;
c15_144__hi.. - (1 - phi_bar_0_1_1_19_3_)*12926634.581190266 - (25500*x_0_1_ + 0 + 3508340.6610421049 + (-21837510.99156316)) =l= 0 ;
c15_145__hi.. - (1 - phi_bar_0_1_1_22_0_)*0 - (0 + 0 + 6447294.525497565) =l= 0 ;
c15_146__hi.. - (1 - phi_bar_0_1_1_22_1_)*59611380.075847849 - (74391.85990958729*x_0_1_ + 117955.94700919506*y_0_1_ + (-75980998.39918814)) =l= 0 ;
c15_147__hi.. - (1 - phi_bar_0_1_1_22_2_)*8375733.118988743 - (0 + 19500*y_0_1_ + (-6447294.525497565) + (-2029058.2117536527)) =l= 0 ;
c15_148__hi.. - (1 - phi_bar_0_1_1_22_3_)*0 - ((-74391.85990958729)*x_0_1_ + (-98455.94700919506)*y_0_1_ + 73951940.18743449) =l= 0 ;
c15_149__hi.. - (1 - phi_bar_0_1_1_23_0_)*0 - (0 + 0 + 13368340.661042105) =l= 0 ;
c15_150__hi.. - (1 - phi_bar_0_1_1_23_1_)*43176404.833615474 - (48891.859909587285*x_0_1_ + 117955.94700919506*y_0_1_ + (-54143487.40762498)) =l= 0 ;
c15_151__hi.. - (1 - phi_bar_0_1_1_23_2_)*0 - ((-25500)*x_0_1_ + 0 + (-13368340.661042105) + 21837510.99156316) =l= 0 ;
c15_152__hi.. - (1 - phi_bar_0_1_1_23_3_)*0 - ((-74391.85990958729)*x_0_1_ + (-117955.94700919506)*y_0_1_ + 75980998.39918814) =l= 0 ;
c15_153__hi.. - (1 - phi_bar_0_1_1_24_0_)*6165733.118988742 - (0 + 19500*y_0_1_ + (-4237294.525497565) + (-2029058.2117536527)) =l= 0 ;
c15_154__hi.. - (1 - phi_bar_0_1_1_24_1_)*0 - ((-25500)*x_0_1_ + 0 + (-11158340.661042105) + 21837510.99156316) =l= 0 ;
c15_155__hi.. - (1 - phi_bar_0_1_1_24_2_)*0 - (0 + (-19500)*y_0_1_ + 6447294.525497565 + 2029058.2117536527) =l= 0 ;
c15_156__hi.. - (1 - phi_bar_0_1_1_24_3_)*3066634.5811902657 - (25500*x_0_1_ + 0 + 13368340.661042105 + (-21837510.99156316)) =l= 0 ;
c15_157__hi.. - (1 - phi_bar_0_1_1_27_0_)*0 - (0 + 0 + 5831348.7927669827) =l= 0 ;
c15_158__hi.. - (1 - phi_bar_0_1_1_27_1_)*55677788.22093372 - (72891.85990958729*x_0_1_ + 87955.94700919506*y_0_1_ + (-71574810.911013648)) =l= 0 ;
c15_159__hi.. - (1 - phi_bar_0_1_1_27_2_)*7611445.9559896085 - (0 + 18000*y_0_1_ + (-5831348.7927669827) + (-1872976.8108495257)) =l= 0 ;
c15_160__hi.. - (1 - phi_bar_0_1_1_27_3_)*0 - ((-72891.85990958729)*x_0_1_ + (-69955.94700919506)*y_0_1_ + 69701834.10016413) =l= 0 ;
c15_161__hi.. - (1 - phi_bar_0_1_1_28_0_)*0 - (0 + 0 + 8795594.700919507) =l= 0 ;
c15_162__hi.. - (1 - phi_bar_0_1_1_28_1_)*41176339.477787524 - (50391.859909587285*x_0_1_ + 87955.94700919506*y_0_1_ + (-52306418.859634399)) =l= 0 ;
c15_163__hi.. - (1 - phi_bar_0_1_1_28_2_)*0 - ((-22500)*x_0_1_ + 0 + (-8795594.700919507) + 19268392.05137926) =l= 0 ;
c15_164__hi.. - (1 - phi_bar_0_1_1_28_3_)*0 - ((-72891.85990958729)*x_0_1_ + (-87955.94700919506)*y_0_1_ + 71574810.911013648) =l= 0 ;
c15_165__hi.. - (1 - phi_bar_0_1_1_29_0_)*5811445.9559896085 - (0 + 18000*y_0_1_ + (-4031348.7927669827) + (-1872976.8108495257)) =l= 0 ;
c15_166__hi.. - (1 - phi_bar_0_1_1_29_1_)*0 - ((-22500)*x_0_1_ + 0 + (-6995594.700919506) + 19268392.05137926) =l= 0 ;
c15_167__hi.. - (1 - phi_bar_0_1_1_29_2_)*0 - (0 + (-18000)*y_0_1_ + 5831348.7927669827 + 1872976.8108495257) =l= 0 ;
c15_168__hi.. - (1 - phi_bar_0_1_1_29_3_)*5705854.0422267038 - (22500*x_0_1_ + 0 + 8795594.700919507 + (-19268392.05137926)) =l= 0 ;
c15_169__hi.. - (1 - phi_bar_0_1_1_32_0_)*0 - (0 + 0 + 5059457.3273058198) =l= 0 ;
c15_170__hi.. - (1 - phi_bar_0_1_1_32_1_)*54792827.54491739 - (75891.85990958729*x_0_1_ + 59455.947009195064*y_0_1_ + (-71178383.23401913)) =l= 0 ;
c15_171__hi.. - (1 - phi_bar_0_1_1_32_2_)*6542871.62999134 - (0 + 15000*y_0_1_ + (-5059457.3273058198) + (-1560814.0090412714)) =l= 0 ;
c15_172__hi.. - (1 - phi_bar_0_1_1_32_3_)*0 - ((-75891.85990958729)*x_0_1_ + (-44455.947009195064)*y_0_1_ + 69617569.22497785) =l= 0 ;
c15_173__hi.. - (1 - phi_bar_0_1_1_33_0_)*0 - (0 + 0 + 6341967.680980806) =l= 0 ;
c15_174__hi.. - (1 - phi_bar_0_1_1_33_1_)*39324615.552228108 - (51891.859909587285*x_0_1_ + 59455.947009195064*y_0_1_ + (-50625431.712547928)) =l= 0 ;
c15_175__hi.. - (1 - phi_bar_0_1_1_33_2_)*0 - ((-24000)*x_0_1_ + 0 + (-6341967.680980806) + 20552951.52147121) =l= 0 ;
c15_176__hi.. - (1 - phi_bar_0_1_1_33_3_)*0 - ((-75891.85990958729)*x_0_1_ + (-59455.947009195064)*y_0_1_ + 71178383.23401913) =l= 0 ;
c15_177__hi.. - (1 - phi_bar_0_1_1_34_0_)*4942871.62999134 - (0 + 15000*y_0_1_ + (-3459457.3273058194) + (-1560814.0090412714)) =l= 0 ;
c15_178__hi.. - (1 - phi_bar_0_1_1_34_1_)*0 - ((-24000)*x_0_1_ + 0 + (-4741967.680980806) + 20552951.52147121) =l= 0 ;
c15_179__hi.. - (1 - phi_bar_0_1_1_34_2_)*0 - (0 + (-15000)*y_0_1_ + 5059457.3273058198 + 1560814.0090412714) =l= 0 ;
c15_180__hi.. - (1 - phi_bar_0_1_1_34_3_)*9126244.311708485 - (24000*x_0_1_ + 0 + 6341967.680980806 + (-20552951.52147121)) =l= 0 ;
c15_181__hi.. - (1 - phi_bar_0_1_1_37_0_)*0 - (0 + 0 + 6317294.525497565) =l= 0 ;
c15_182__hi.. - (1 - phi_bar_0_1_1_37_1_)*50040813.870728739 - (72891.85990958729*x_0_1_ + 30955.947009195064*y_0_1_ + (-65643717.67665682)) =l= 0 ;
c15_183__hi.. - (1 - phi_bar_0_1_1_37_2_)*8245733.118988742 - (0 + 19500*y_0_1_ + (-6317294.525497565) + (-2029058.2117536527)) =l= 0 ;
c15_184__hi.. - (1 - phi_bar_0_1_1_37_3_)*0 - ((-72891.85990958729)*x_0_1_ + (-11455.947009195064)*y_0_1_ + 63614659.464903168) =l= 0 ;
c15_185__hi.. - (1 - phi_bar_0_1_1_38_0_)*0 - (0 + 0 + 3301967.6809808062) =l= 0 ;
c15_186__hi.. - (1 - phi_bar_0_1_1_38_1_)*34572601.878039449 - (48891.859909587285*x_0_1_ + 30955.947009195064*y_0_1_ + (-45090766.15518561)) =l= 0 ;
c15_187__hi.. - (1 - phi_bar_0_1_1_38_2_)*0 - ((-24000)*x_0_1_ + 0 + (-3301967.6809808062) + 20552951.52147121) =l= 0 ;
c15_188__hi.. - (1 - phi_bar_0_1_1_38_3_)*0 - ((-72891.85990958729)*x_0_1_ + (-30955.947009195064)*y_0_1_ + 65643717.67665682) =l= 0 ;
c15_189__hi.. - (1 - phi_bar_0_1_1_39_0_)*6165733.118988742 - (0 + 19500*y_0_1_ + (-4237294.525497565) + (-2029058.2117536527)) =l= 0 ;
c15_190__hi.. - (1 - phi_bar_0_1_1_39_1_)*0 - ((-24000)*x_0_1_ + 0 + (-1221967.6809808065) + 20552951.52147121) =l= 0 ;
c15_191__hi.. - (1 - phi_bar_0_1_1_39_2_)*0 - (0 + (-19500)*y_0_1_ + 6317294.525497565 + 2029058.2117536527) =l= 0 ;
c15_192__hi.. - (1 - phi_bar_0_1_1_39_3_)*12166244.311708486 - (24000*x_0_1_ + 0 + 3301967.6809808062 + (-20552951.52147121)) =l= 0 ;
c15_193__hi.. - (1 - phi_bar_0_1_2_2_0_)*0 - (0 + 0 + 2738214.1001851899) =l= 0 ;
c15_194__hi.. - (1 - phi_bar_0_1_2_2_1_)*27228093.064334065 - (31594.778079059884*x_0_1_ + 112435.77056213892*y_0_1_ + (-34502060.147763878)) =l= 0 ;
c15_195__hi.. - (1 - phi_bar_0_1_2_2_2_)*4185273.3316449299 - (0 + 19500*y_0_1_ + (-2738214.1001851899) + (-1547678.8497222152)) =l= 0 ;
c15_196__hi.. - (1 - phi_bar_0_1_2_2_3_)*0 - ((-31594.778079059884)*x_0_1_ + (-92935.770562138918)*y_0_1_ + 32954381.298041664) =l= 0 ;
c15_197__hi.. - (1 - phi_bar_0_1_2_3_0_)*0 - (0 + 0 + 11993148.859961484) =l= 0 ;
c15_198__hi.. - (1 - phi_bar_0_1_2_3_1_)*12883109.303173756 - (7594.7780790598827*x_0_1_ + 112435.77056213892*y_0_1_ + (-15072336.85782165)) =l= 0 ;
c15_199__hi.. - (1 - phi_bar_0_1_2_3_2_)*0 - ((-24000)*x_0_1_ + 0 + (-11993148.859961484) + 19429723.289942227) =l= 0 ;
c15_200__hi.. - (1 - phi_bar_0_1_2_3_3_)*0 - ((-31594.778079059884)*x_0_1_ + (-112435.77056213892)*y_0_1_ + 34502060.147763878) =l= 0 ;
c15_201__hi.. - (1 - phi_bar_0_1_2_4_0_)*2105273.3316449299 - (0 + 19500*y_0_1_ + (-658214.10018518986) + (-1547678.8497222152)) =l= 0 ;
c15_202__hi.. - (1 - phi_bar_0_1_2_4_1_)*0 - ((-24000)*x_0_1_ + 0 + (-9913148.859961483) + 19429723.289942227) =l= 0 ;
c15_203__hi.. - (1 - phi_bar_0_1_2_4_2_)*0 - (0 + (-19500)*y_0_1_ + 2738214.1001851899 + 1547678.8497222152) =l= 0 ;
c15_204__hi.. - (1 - phi_bar_0_1_2_4_3_)*2351834.9011988249 - (24000*x_0_1_ + 0 + 11993148.859961484 + (-19429723.289942227)) =l= 0 ;
c15_205__hi.. - (1 - phi_bar_0_1_2_7_0_)*0 - (0 + 0 + 3088845.954045589) =l= 0 ;
c15_206__hi.. - (1 - phi_bar_0_1_2_7_1_)*25898409.577930056 - (33094.778079059884*x_0_1_ + 82435.770562138918*y_0_1_ + (-33335373.46919724)) =l= 0 ;
c15_207__hi.. - (1 - phi_bar_0_1_2_7_2_)*4647217.434079154 - (0 + 21000*y_0_1_ + (-3088845.954045589) + (-1666731.0689316164)) =l= 0 ;
c15_208__hi.. - (1 - phi_bar_0_1_2_7_3_)*0 - ((-33094.778079059884)*x_0_1_ + (-61435.770562138918)*y_0_1_ + 31668642.400265623) =l= 0 ;
c15_209__hi.. - (1 - phi_bar_0_1_2_8_0_)*0 - (0 + 0 + 8243577.056213892) =l= 0 ;
c15_210__hi.. - (1 - phi_bar_0_1_2_8_1_)*12449987.301842272 - (10594.778079059883*x_0_1_ + 82435.770562138918*y_0_1_ + (-15120007.884876406)) =l= 0 ;
c15_211__hi.. - (1 - phi_bar_0_1_2_8_2_)*0 - ((-22500)*x_0_1_ + 0 + (-8243577.056213892) + 18215365.584320836) =l= 0 ;
c15_212__hi.. - (1 - phi_bar_0_1_2_8_3_)*0 - ((-33094.778079059884)*x_0_1_ + (-82435.770562138918)*y_0_1_ + 33335373.46919724) =l= 0 ;
c15_213__hi.. - (1 - phi_bar_0_1_2_9_0_)*2547217.4340791553 - (0 + 21000*y_0_1_ + (-988845.95404558908) + (-1666731.0689316164)) =l= 0 ;
c15_214__hi.. - (1 - phi_bar_0_1_2_9_1_)*0 - ((-22500)*x_0_1_ + 0 + (-6143577.056213892) + 18215365.584320836) =l= 0 ;
c15_215__hi.. - (1 - phi_bar_0_1_2_9_2_)*0 - (0 + (-21000)*y_0_1_ + 3088845.954045589 + 1666731.0689316164) =l= 0 ;
c15_216__hi.. - (1 - phi_bar_0_1_2_9_3_)*5204845.219873894 - (22500*x_0_1_ + 0 + 8243577.056213892 + (-18215365.584320836)) =l= 0 ;
c15_217__hi.. - (1 - phi_bar_0_1_2_12_0_)*0 - (0 + 0 + 2106318.538603992) =l= 0 ;
c15_218__hi.. - (1 - phi_bar_0_1_2_12_1_)*22664290.872807197 - (31594.778079059884*x_0_1_ + 50935.770562138918*y_0_1_ + (-29620919.160178434)) =l= 0 ;
c15_219__hi.. - (1 - phi_bar_0_1_2_12_2_)*3219441.0243422538 - (0 + 15000*y_0_1_ + (-2106318.538603992) + (-1190522.1920940117)) =l= 0 ;
c15_220__hi.. - (1 - phi_bar_0_1_2_12_3_)*0 - ((-31594.778079059884)*x_0_1_ + (-35935.770562138918)*y_0_1_ + 28430396.96808442) =l= 0 ;
c15_221__hi.. - (1 - phi_bar_0_1_2_13_0_)*0 - (0 + 0 + 5772720.663709077) =l= 0 ;
c15_222__hi.. - (1 - phi_bar_0_1_2_13_1_)*7422745.626574366 - (6094.7780790598827*x_0_1_ + 50935.770562138918*y_0_1_ + (-8976838.164614815)) =l= 0 ;
c15_223__hi.. - (1 - phi_bar_0_1_2_13_2_)*0 - ((-25500)*x_0_1_ + 0 + (-5772720.663709077) + 20644080.995563615) =l= 0 ;
c15_224__hi.. - (1 - phi_bar_0_1_2_13_3_)*0 - ((-31594.778079059884)*x_0_1_ + (-50935.770562138918)*y_0_1_ + 29620919.160178434) =l= 0 ;
c15_225__hi.. - (1 - phi_bar_0_1_2_14_0_)*1519441.0243422538 - (0 + 15000*y_0_1_ + (-406318.53860399214) + (-1190522.1920940117)) =l= 0 ;
c15_226__hi.. - (1 - phi_bar_0_1_2_14_1_)*0 - ((-25500)*x_0_1_ + 0 + (-4072720.663709077) + 20644080.995563615) =l= 0 ;
c15_227__hi.. - (1 - phi_bar_0_1_2_14_2_)*0 - (0 + (-15000)*y_0_1_ + 2106318.538603992 + 1190522.1920940117) =l= 0 ;
c15_228__hi.. - (1 - phi_bar_0_1_2_14_3_)*9468824.582523748 - (25500*x_0_1_ + 0 + 5772720.663709077 + (-20644080.995563615)) =l= 0 ;
c15_229__hi.. - (1 - phi_bar_0_1_2_17_0_)*0 - (0 + 0 + 3228845.954045589) =l= 0 ;
c15_230__hi.. - (1 - phi_bar_0_1_2_17_1_)*22453793.368623357 - (34594.778079059884*x_0_1_ + 23935.770562138918*y_0_1_ + (-29906694.625651985)) =l= 0 ;
c15_231__hi.. - (1 - phi_bar_0_1_2_17_2_)*4787217.434079154 - (0 + 21000*y_0_1_ + (-3228845.954045589) + (-1666731.0689316164)) =l= 0 ;
c15_232__hi.. - (1 - phi_bar_0_1_2_17_3_)*0 - ((-34594.778079059884)*x_0_1_ + (-2935.7705621389177)*y_0_1_ + 28239963.556720369) =l= 0 ;
c15_233__hi.. - (1 - phi_bar_0_1_2_18_0_)*0 - (0 + 0 + 2712720.663709077) =l= 0 ;
c15_234__hi.. - (1 - phi_bar_0_1_2_18_1_)*7212248.1223905338 - (9094.778079059882*x_0_1_ + 23935.770562138918*y_0_1_ + (-9262613.630088372)) =l= 0 ;
c15_235__hi.. - (1 - phi_bar_0_1_2_18_2_)*0 - ((-25500)*x_0_1_ + 0 + (-2712720.663709077) + 20644080.995563615) =l= 0 ;
c15_236__hi.. - (1 - phi_bar_0_1_2_18_3_)*0 - ((-34594.778079059884)*x_0_1_ + (-23935.770562138918)*y_0_1_ + 29906694.625651985) =l= 0 ;
c15_237__hi.. - (1 - phi_bar_0_1_2_19_0_)*2407217.4340791553 - (0 + 21000*y_0_1_ + (-848845.95404558908) + (-1666731.0689316164)) =l= 0 ;
c15_238__hi.. - (1 - phi_bar_0_1_2_19_1_)*0 - ((-25500)*x_0_1_ + 0 + (-332720.66370907705) + 20644080.995563615) =l= 0 ;
c15_239__hi.. - (1 - phi_bar_0_1_2_19_2_)*0 - (0 + (-21000)*y_0_1_ + 3228845.954045589 + 1666731.0689316164) =l= 0 ;
c15_240__hi.. - (1 - phi_bar_0_1_2_19_3_)*12528824.582523748 - (25500*x_0_1_ + 0 + 2712720.663709077 + (-20644080.995563615)) =l= 0 ;
c15_241__hi.. - (1 - phi_bar_0_1_2_22_0_)*0 - (0 + 0 + 6768214.100185189) =l= 0 ;
c15_242__hi.. - (1 - phi_bar_0_1_2_22_1_)*54910186.85300833 - (78094.77807905987*x_0_1_ + 110935.77056213892*y_0_1_ + (-72028096.802817538)) =l= 0 ;
c15_243__hi.. - (1 - phi_bar_0_1_2_22_2_)*8215273.331644929 - (0 + 19500*y_0_1_ + (-6768214.100185189) + (-1547678.8497222152)) =l= 0 ;
c15_244__hi.. - (1 - phi_bar_0_1_2_22_3_)*0 - ((-78094.77807905987)*x_0_1_ + (-91435.770562138918)*y_0_1_ + 70480417.95309531) =l= 0 ;
c15_245__hi.. - (1 - phi_bar_0_1_2_23_0_)*0 - (0 + 0 + 12572720.663709078) =l= 0 ;
c15_246__hi.. - (1 - phi_bar_0_1_2_23_1_)*39668641.606775507 - (52594.778079059884*x_0_1_ + 110935.77056213892*y_0_1_ + (-51384015.807253927)) =l= 0 ;
c15_247__hi.. - (1 - phi_bar_0_1_2_23_2_)*0 - ((-25500)*x_0_1_ + 0 + (-12572720.663709078) + 20644080.995563615) =l= 0 ;
c15_248__hi.. - (1 - phi_bar_0_1_2_23_3_)*0 - ((-78094.77807905987)*x_0_1_ + (-110935.77056213892)*y_0_1_ + 72028096.802817538) =l= 0 ;
c15_249__hi.. - (1 - phi_bar_0_1_2_24_0_)*6005273.331644929 - (0 + 19500*y_0_1_ + (-4558214.100185189) + (-1547678.8497222152)) =l= 0 ;
c15_250__hi.. - (1 - phi_bar_0_1_2_24_1_)*0 - ((-25500)*x_0_1_ + 0 + (-10362720.663709078) + 20644080.995563615) =l= 0 ;
c15_251__hi.. - (1 - phi_bar_0_1_2_24_2_)*0 - (0 + (-19500)*y_0_1_ + 6768214.100185189 + 1547678.8497222152) =l= 0 ;
c15_252__hi.. - (1 - phi_bar_0_1_2_24_3_)*2668824.5825237483 - (25500*x_0_1_ + 0 + 12572720.663709078 + (-20644080.995563615)) =l= 0 ;
c15_253__hi.. - (1 - phi_bar_0_1_2_27_0_)*0 - (0 + 0 + 6127582.2463247906) =l= 0 ;
c15_254__hi.. - (1 - phi_bar_0_1_2_27_1_)*51787380.39645928 - (76594.77807905987*x_0_1_ + 80935.770562138918*y_0_1_ + (-68432694.71300812)) =l= 0 ;
c15_255__hi.. - (1 - phi_bar_0_1_2_27_2_)*7463329.2292107046 - (0 + 18000*y_0_1_ + (-6127582.2463247906) + (-1428626.630512814)) =l= 0 ;
c15_256__hi.. - (1 - phi_bar_0_1_2_27_3_)*0 - ((-76594.77807905987)*x_0_1_ + (-62935.770562138918)*y_0_1_ + 67004068.082495309) =l= 0 ;
c15_257__hi.. - (1 - phi_bar_0_1_2_28_0_)*0 - (0 + 0 + 8093577.056213892) =l= 0 ;
c15_258__hi.. - (1 - phi_bar_0_1_2_28_1_)*38338958.120371506 - (54094.778079059884*x_0_1_ + 80935.770562138918*y_0_1_ + (-50217329.12868729)) =l= 0 ;
c15_259__hi.. - (1 - phi_bar_0_1_2_28_2_)*0 - ((-22500)*x_0_1_ + 0 + (-8093577.056213892) + 18215365.584320836) =l= 0 ;
c15_260__hi.. - (1 - phi_bar_0_1_2_28_3_)*0 - ((-76594.77807905987)*x_0_1_ + (-80935.770562138918)*y_0_1_ + 68432694.71300812) =l= 0 ;
c15_261__hi.. - (1 - phi_bar_0_1_2_29_0_)*5663329.2292107046 - (0 + 18000*y_0_1_ + (-4327582.2463247906) + (-1428626.630512814)) =l= 0 ;
c15_262__hi.. - (1 - phi_bar_0_1_2_29_1_)*0 - ((-22500)*x_0_1_ + 0 + (-6293577.056213892) + 18215365.584320836) =l= 0 ;
c15_263__hi.. - (1 - phi_bar_0_1_2_29_2_)*0 - (0 + (-18000)*y_0_1_ + 6127582.2463247906 + 1428626.630512814) =l= 0 ;
c15_264__hi.. - (1 - phi_bar_0_1_2_29_3_)*5354845.219873894 - (22500*x_0_1_ + 0 + 8093577.056213892 + (-18215365.584320836)) =l= 0 ;
c15_265__hi.. - (1 - phi_bar_0_1_2_32_0_)*0 - (0 + 0 + 5306318.538603992) =l= 0 ;
c15_266__hi.. - (1 - phi_bar_0_1_2_32_1_)*51465570.643701628 - (79594.77807905987*x_0_1_ + 52435.770562138918*y_0_1_ + (-68599417.95927228)) =l= 0 ;
c15_267__hi.. - (1 - phi_bar_0_1_2_32_2_)*6419441.0243422538 - (0 + 15000*y_0_1_ + (-5306318.538603992) + (-1190522.1920940117)) =l= 0 ;
c15_268__hi.. - (1 - phi_bar_0_1_2_32_3_)*0 - ((-79594.77807905987)*x_0_1_ + (-37435.770562138918)*y_0_1_ + 67408895.76717826) =l= 0 ;
c15_269__hi.. - (1 - phi_bar_0_1_2_33_0_)*0 - (0 + 0 + 5593148.8599614836) =l= 0 ;
c15_270__hi.. - (1 - phi_bar_0_1_2_33_1_)*37120586.88254132 - (55594.778079059884*x_0_1_ + 52435.770562138918*y_0_1_ + (-49169694.66933005)) =l= 0 ;
c15_271__hi.. - (1 - phi_bar_0_1_2_33_2_)*0 - ((-24000)*x_0_1_ + 0 + (-5593148.8599614836) + 19429723.289942227) =l= 0 ;
c15_272__hi.. - (1 - phi_bar_0_1_2_33_3_)*0 - ((-79594.77807905987)*x_0_1_ + (-52435.770562138918)*y_0_1_ + 68599417.95927228) =l= 0 ;
c15_273__hi.. - (1 - phi_bar_0_1_2_34_0_)*4819441.0243422538 - (0 + 15000*y_0_1_ + (-3706318.538603992) + (-1190522.1920940117)) =l= 0 ;
c15_274__hi.. - (1 - phi_bar_0_1_2_34_1_)*0 - ((-24000)*x_0_1_ + 0 + (-3993148.8599614836) + 19429723.289942227) =l= 0 ;
c15_275__hi.. - (1 - phi_bar_0_1_2_34_2_)*0 - (0 + (-15000)*y_0_1_ + 5306318.538603992 + 1190522.1920940117) =l= 0 ;
c15_276__hi.. - (1 - phi_bar_0_1_2_34_3_)*8751834.901198824 - (24000*x_0_1_ + 0 + 5593148.8599614836 + (-19429723.289942227)) =l= 0 ;
c15_277__hi.. - (1 - phi_bar_0_1_2_37_0_)*0 - (0 + 0 + 6638214.100185189) =l= 0 ;
c15_278__hi.. - (1 - phi_bar_0_1_2_37_1_)*47557514.950653888 - (76594.77807905987*x_0_1_ + 23935.770562138918*y_0_1_ + (-63908710.383050874)) =l= 0 ;
c15_279__hi.. - (1 - phi_bar_0_1_2_37_2_)*8085273.331644929 - (0 + 19500*y_0_1_ + (-6638214.100185189) + (-1547678.8497222152)) =l= 0 ;
c15_280__hi.. - (1 - phi_bar_0_1_2_37_3_)*0 - ((-76594.77807905987)*x_0_1_ + (-4435.7705621389177)*y_0_1_ + 62361031.53332866) =l= 0 ;
c15_281__hi.. - (1 - phi_bar_0_1_2_38_0_)*0 - (0 + 0 + 2553148.8599614836) =l= 0 ;
c15_282__hi.. - (1 - phi_bar_0_1_2_38_1_)*33212531.189493589 - (52594.778079059884*x_0_1_ + 23935.770562138918*y_0_1_ + (-44478987.093108654)) =l= 0 ;
c15_283__hi.. - (1 - phi_bar_0_1_2_38_2_)*0 - ((-24000)*x_0_1_ + 0 + (-2553148.8599614836) + 19429723.289942227) =l= 0 ;
c15_284__hi.. - (1 - phi_bar_0_1_2_38_3_)*0 - ((-76594.77807905987)*x_0_1_ + (-23935.770562138918)*y_0_1_ + 63908710.383050874) =l= 0 ;
c15_285__hi.. - (1 - phi_bar_0_1_2_39_0_)*6005273.331644929 - (0 + 19500*y_0_1_ + (-4558214.100185189) + (-1547678.8497222152)) =l= 0 ;
c15_286__hi.. - (1 - phi_bar_0_1_2_39_1_)*0 - ((-24000)*x_0_1_ + 0 + (-473148.85996148369) + 19429723.289942227) =l= 0 ;
c15_287__hi.. - (1 - phi_bar_0_1_2_39_2_)*0 - (0 + (-19500)*y_0_1_ + 6638214.100185189 + 1547678.8497222152) =l= 0 ;
c15_288__hi.. - (1 - phi_bar_0_1_2_39_3_)*11791834.901198825 - (24000*x_0_1_ + 0 + 2553148.8599614836 + (-19429723.289942227)) =l= 0 ;
c16_1__hi.. 0 + 0 + 2939044.5938348006 - ((-0.012215108693869138) + 2939044.6060499093*phi_bar_0_1_0_2_0_) =l= 0 ;
c16_2__hi.. 33912.05300578616*x_0_1_ + 25638.61749768661*y_0_1_ + (-9469922.254676284) - ((-0.039535103477390289) + 2372781.1295508835*phi_bar_0_1_0_2_1_) =l= 0 ;
c16_3__hi.. 0 + 19500*y_0_1_ + (-2939044.5938348006) + (-1246433.1092477993) - ((-0.017476515942016106) + 0.017476515942016106*phi_bar_0_1_0_2_2_) =l= 0 ;
c16_4__hi.. (-33912.05300578616)*x_0_1_ + (-6138.6174976866096)*y_0_1_ + 8223489.145428486 - ((-0.03432128430838304) + 1007065.8494384991*phi_bar_0_1_0_2_3_) =l= 0 ;
c16_5__hi.. 0 + 0 + 2734785.8664199049 - ((-0.011366178887809658) + 2734785.8777860836*phi_bar_0_1_0_3_0_) =l= 0 ;
c16_6__hi.. 9912.053005786159*x_0_1_ + 25638.61749768661*y_0_1_ + (-3927743.4550464284) - ((-0.016438533000526466) + 1006297.177302251*phi_bar_0_1_0_3_1_) =l= 0 ;
c16_7__hi.. (-24000)*x_0_1_ + 0 + (-2734785.8664199049) + 5542178.7996298568 - ((-0.034500050074934098) + 0.034500050074934098*phi_bar_0_1_0_3_2_) =l= 0 ;
c16_8__hi.. (-33912.05300578616)*x_0_1_ + (-25638.61749768661)*y_0_1_ + 9469922.254676284 - ((-0.039535103477390289) + 2152879.3456376409*phi_bar_0_1_0_3_3_) =l= 0 ;
c16_9__hi.. 0 + 19500*y_0_1_ + (-859044.5938348006) + (-1246433.1092477993) - ((-0.008831724999903601) + 0.008831724999903601*phi_bar_0_1_0_4_0_) =l= 0 ;
c16_10__hi.. (-24000)*x_0_1_ + 0 + (-654785.8664199047) + 5542178.7996298568 - ((-0.025855259132821596) + 0.025855259132821596*phi_bar_0_1_0_4_1_) =l= 0 ;
c16_11__hi.. 0 + (-19500)*y_0_1_ + 2939044.5938348006 + 1246433.1092477993 - ((-0.017476515942016106) + 4084858.10229664*phi_bar_0_1_0_4_2_) =l= 0 ;
c16_12__hi.. 24000*x_0_1_ + 0 + 2734785.8664199049 + (-5542178.7996298568) - ((-0.034500050074934098) + 4101269.830072016*phi_bar_0_1_0_4_3_) =l= 0 ;
c16_13__hi.. 0 + 0 + 2536138.250231339 - ((-0.01054056969881968) + 2536138.2607719088*phi_bar_0_1_0_6_0_) =l= 0 ;
c16_14__hi.. 35412.05300578616*x_0_1_ + (-25361.38250231339)*y_0_1_ + (-6556406.4516204465) - ((-0.027430434789062732) + 3506476.4531931849*phi_bar_0_1_0_6_1_) =l= 0 ;
c16_15__hi.. 22500*x_0_1_ + 0 + (-2536138.250231339) + (-5195792.624652991) - ((-0.03222857393674884) + 0.03222857393674884*phi_bar_0_1_0_6_2_) =l= 0 ;
c16_16__hi.. (-12912.05300578616)*x_0_1_ + 25361.38250231339*y_0_1_ + 1360613.826967455 - ((-0.0057731947727010669) + 683260.8872124428*phi_bar_0_1_0_6_3_) =l= 0 ;
c16_17__hi.. 0 + 0 + 3305124.947206708 - ((-0.013736593368347412) + 3305124.9609433017*phi_bar_0_1_0_7_0_) =l= 0 ;
c16_18__hi.. 35412.05300578616*x_0_1_ + (-4361.38250231339)*y_0_1_ + (-7898719.030810384) - ((-0.032976546909681465) + 2272523.468447409*phi_bar_0_1_0_7_1_) =l= 0 ;
c16_19__hi.. 0 + 21000*y_0_1_ + (-3305124.947206708) + (-1342312.5791899376) - ((-0.019402724250967222) + 0.019402724250967222*phi_bar_0_1_0_7_2_) =l= 0 ;
c16_20__hi.. (-35412.05300578616)*x_0_1_ + 25361.38250231339*y_0_1_ + 6556406.4516204465 - ((-0.027430434789062732) + 1112110.225289625*phi_bar_0_1_0_7_3_) =l= 0 ;
c16_21__hi.. 0 + 21000*y_0_1_ + (-1205124.9472067081) + (-1342312.5791899376) - ((-0.010674810319026716) + 0.010674810319026716*phi_bar_0_1_0_9_0_) =l= 0 ;
c16_22__hi.. (-22500)*x_0_1_ + 0 + 2536138.250231339 + 5195792.624652991 - ((-0.03222857393674884) + 2964987.598879855*phi_bar_0_1_0_9_1_) =l= 0 ;
c16_23__hi.. 0 + (-21000)*y_0_1_ + 3305124.947206708 + 1342312.5791899376 - ((-0.019402724250967222) + 4539077.956901319*phi_bar_0_1_0_9_2_) =l= 0 ;
c16_24__hi.. 22500*x_0_1_ + 0 + (-436138.250231339) + (-5195792.624652991) - ((-0.02350066000480833) + 844940.456849379*phi_bar_0_1_0_9_3_) =l= 0 ;
c16_25__hi.. 0 + 0 + 5764290.0169288516 - ((-0.023957251022142339) + 5764290.040886102*phi_bar_0_1_0_11_0_) =l= 0 ;
c16_26__hi.. 33912.05300578616*x_0_1_ + (-50861.38250231339)*y_0_1_ + (-4580069.2876272267) - ((-0.019289519101333585) + 4919442.687691841*phi_bar_0_1_0_11_1_) =l= 0 ;
c16_27__hi.. 25500*x_0_1_ + 0 + (-5764290.0169288516) + (-5888564.9746067235) - ((-0.048536989158462059) + 0.048536989158462059*phi_bar_0_1_0_11_2_) =l= 0 ;
c16_28__hi.. (-8412.053005786159)*x_0_1_ + 50861.38250231339*y_0_1_ + (-1308495.6869794959) - ((-0.005652562879587426) + 1037037.935596245*phi_bar_0_1_0_11_3_) =l= 0 ;
c16_29__hi.. 0 + 0 + 2260803.5337190772 - ((-0.009396237456822413) + 2260803.5431153146*phi_bar_0_1_0_12_0_) =l= 0 ;
c16_30__hi.. 33912.05300578616*x_0_1_ + (-35861.38250231339)*y_0_1_ + (-5538863.987048611) - ((-0.023225479819361766) + 4038047.6985621685*phi_bar_0_1_0_12_1_) =l= 0 ;
c16_31__hi.. 0 + 15000*y_0_1_ + (-2260803.5337190772) + (-958794.699421384) - ((-0.013443473801550849) + 0.013443473801550849*phi_bar_0_1_0_12_2_) =l= 0 ;
c16_32__hi.. (-33912.05300578616)*x_0_1_ + 50861.38250231339*y_0_1_ + 4580069.2876272267 - ((-0.019289519101333585) + 1523067.174509135*phi_bar_0_1_0_12_3_) =l= 0 ;
c16_33__hi.. 0 + 15000*y_0_1_ + (-560803.5337190773) + (-958794.699421384) - ((-0.0063780196661704387) + 0.0063780196661704387*phi_bar_0_1_0_14_0_) =l= 0 ;
c16_34__hi.. (-25500)*x_0_1_ + 0 + 5764290.0169288516 + 5888564.9746067235 - ((-0.048536989158462059) + 6250319.290741774*phi_bar_0_1_0_14_1_) =l= 0 ;
c16_35__hi.. 0 + (-15000)*y_0_1_ + 2260803.5337190772 + 958794.699421384 - ((-0.013443473801550849) + 3142198.5402281848*phi_bar_0_1_0_14_2_) =l= 0 ;
c16_36__hi.. 25500*x_0_1_ + 0 + (-4064290.0169288516) + (-5888564.9746067235) - ((-0.041471535023081645) + 0.041471535023081645*phi_bar_0_1_0_14_3_) =l= 0 ;
c16_37__hi.. 0 + 0 + 9504290.016928851 - ((-0.03950125011997924) + 9504290.056430101*phi_bar_0_1_0_16_0_) =l= 0 ;
c16_38__hi.. 36912.05300578616*x_0_1_ + (-83861.38250231338)*y_0_1_ + (-3163493.298853915) - ((-0.013528760314948887) + 7029322.157819485*phi_bar_0_1_0_16_1_) =l= 0 ;
c16_39__hi.. 25500*x_0_1_ + 0 + (-9504290.016928851) + (-5888564.9746067235) - ((-0.06408098825629896) + 0.06408098825629896*phi_bar_0_1_0_16_2_) =l= 0 ;
c16_40__hi.. (-11412.05300578616)*x_0_1_ + 83861.38250231338*y_0_1_ + (-2725071.6757528083) - ((-0.011677558103666578) + 1663043.2657328374*phi_bar_0_1_0_16_3_) =l= 0 ;
c16_41__hi.. 0 + 0 + 3445124.947206708 - ((-0.014318454297143447) + 3445124.961525162*phi_bar_0_1_0_17_0_) =l= 0 ;
c16_42__hi.. 36912.05300578616*x_0_1_ + (-62861.38250231339)*y_0_1_ + (-4505805.8780438527) - ((-0.019029775931468089) + 5795369.1730286125*phi_bar_0_1_0_17_1_) =l= 0 ;
c16_43__hi.. 0 + 21000*y_0_1_ + (-3445124.947206708) + (-1342312.5791899376) - ((-0.019984585179763256) + 0.019984585179763256*phi_bar_0_1_0_17_2_) =l= 0 ;
c16_44__hi.. (-36912.05300578616)*x_0_1_ + 83861.38250231338*y_0_1_ + 3163493.298853915 - ((-0.013528760314948887) + 2149072.4928599745*phi_bar_0_1_0_17_3_) =l= 0 ;
c16_45__hi.. 0 + 21000*y_0_1_ + (-1065124.9472067081) + (-1342312.5791899376) - ((-0.010092949390230681) + 0.010092949390230681*phi_bar_0_1_0_19_0_) =l= 0 ;
c16_46__hi.. (-25500)*x_0_1_ + 0 + 9504290.016928851 + 5888564.9746067235 - ((-0.06408098825629896) + 9990319.306285774*phi_bar_0_1_0_19_1_) =l= 0 ;
c16_47__hi.. 0 + (-21000)*y_0_1_ + 3445124.947206708 + 1342312.5791899376 - ((-0.019984585179763256) + 4679077.9574831799*phi_bar_0_1_0_19_2_) =l= 0 ;
c16_48__hi.. 25500*x_0_1_ + 0 + (-7124290.0169288507) + (-5888564.9746067235) - ((-0.054189352466766386) + 0.054189352466766386*phi_bar_0_1_0_19_3_) =l= 0 ;
c16_49__hi.. 0 + 0 + 6969044.5938348016 - ((-0.028964391144212117) + 6969044.6227991926*phi_bar_0_1_0_22_0_) =l= 0 ;
c16_50__hi.. 80412.05300578616*x_0_1_ + 24138.61749768661*y_0_1_ + (-20112014.209016994) - ((-0.0839374753022178) + 4994488.0859919395*phi_bar_0_1_0_22_1_) =l= 0 ;
c16_51__hi.. 0 + 19500*y_0_1_ + (-6969044.5938348016) + (-1246433.1092477993) - ((-0.034225798392359084) + 0.034225798392359084*phi_bar_0_1_0_22_2_) =l= 0 ;
c16_52__hi.. (-80412.05300578616)*x_0_1_ + (-4638.6174976866096)*y_0_1_ + 18865581.099769197 - ((-0.078742935398376998) + 1805214.9818214653*phi_bar_0_1_0_22_3_) =l= 0 ;
c16_53__hi.. 0 + 0 + 2735709.9830711484 - ((-0.011370019654759719) + 2735709.9944411679*phi_bar_0_1_0_23_0_) =l= 0 ;
c16_54__hi.. 54912.05300578616*x_0_1_ + 24138.61749768661*y_0_1_ + (-14223449.234410273) - ((-0.05936408121466989) + 3542598.8866944788*phi_bar_0_1_0_23_1_) =l= 0 ;
c16_55__hi.. (-25500)*x_0_1_ + 0 + (-2735709.9830711484) + 5888564.9746067235 - ((-0.035949757791079437) + 0.035949757791079437*phi_bar_0_1_0_23_2_) =l= 0 ;
c16_56__hi.. (-80412.05300578616)*x_0_1_ + (-24138.61749768661)*y_0_1_ + 20112014.209016994 - ((-0.0839374753022178) + 2951028.478001328*phi_bar_0_1_0_23_3_) =l= 0 ;
c16_57__hi.. 0 + 19500*y_0_1_ + (-4759044.5938348006) + (-1246433.1092477993) - ((-0.025040708016364543) + 0.025040708016364543*phi_bar_0_1_0_24_0_) =l= 0 ;
c16_58__hi.. (-25500)*x_0_1_ + 0 + (-525709.9830711486) + 5888564.9746067235 - ((-0.026764667415084906) + 0.026764667415084906*phi_bar_0_1_0_24_1_) =l= 0 ;
c16_59__hi.. 0 + (-19500)*y_0_1_ + 6969044.5938348016 + 1246433.1092477993 - ((-0.034225798392359084) + 8114858.119045923*phi_bar_0_1_0_24_2_) =l= 0 ;
c16_60__hi.. 25500*x_0_1_ + 0 + 2735709.9830711484 + (-5888564.9746067235) - ((-0.035949757791079437) + 4187599.193744971*phi_bar_0_1_0_24_3_) =l= 0 ;
c16_61__hi.. 0 + 0 + 2386138.250231339 - ((-0.009917147275109644) + 2386138.2601484866*phi_bar_0_1_0_26_0_) =l= 0 ;
c16_62__hi.. 78912.05300578616*x_0_1_ + (-23861.38250231339)*y_0_1_ + (-16697484.9958917) - ((-0.069739879865208007) + 5895089.117784176*phi_bar_0_1_0_26_1_) =l= 0 ;
c16_63__hi.. 22500*x_0_1_ + 0 + (-2386138.250231339) + (-5195792.624652991) - ((-0.031605151513038804) + 0.031605151513038804*phi_bar_0_1_0_26_2_) =l= 0 ;
c16_64__hi.. (-56412.05300578616)*x_0_1_ + 23861.38250231339*y_0_1_ + 11501692.371238708 - ((-0.04805732122158232) + 1486513.9072150195*phi_bar_0_1_0_26_3_) =l= 0 ;
c16_65__hi.. 0 + 0 + 6312964.2404628936 - ((-0.02623762311722777) + 6312964.266700516*phi_bar_0_1_0_27_0_) =l= 0 ;
c16_66__hi.. 78912.05300578616*x_0_1_ + (-5861.38250231339)*y_0_1_ + (-17848038.63519736) - ((-0.0745079904685164) + 4837415.1308735255*phi_bar_0_1_0_27_1_) =l= 0 ;
c16_67__hi.. 0 + 18000*y_0_1_ + (-6312964.2404628936) + (-1150553.6393056607) - ((-0.031094306730901897) + 0.031094306730901897*phi_bar_0_1_0_27_2_) =l= 0 ;
c16_68__hi.. (-78912.05300578616)*x_0_1_ + 23861.38250231339*y_0_1_ + 16697484.9958917 - ((-0.069739879865208007) + 1915363.2453175203*phi_bar_0_1_0_27_3_) =l= 0 ;
c16_69__hi.. 0 + 18000*y_0_1_ + (-4512964.2404628936) + (-1150553.6393056607) - ((-0.023613237646381458) + 0.023613237646381458*phi_bar_0_1_0_29_0_) =l= 0 ;
c16_70__hi.. (-22500)*x_0_1_ + 0 + 2386138.250231339 + 5195792.624652991 - ((-0.031605151513038804) + 2814987.5982564325*phi_bar_0_1_0_29_1_) =l= 0 ;
c16_71__hi.. 0 + (-18000)*y_0_1_ + 6312964.2404628936 + 1150553.6393056607 - ((-0.031094306730901897) + 7370638.263235961*phi_bar_0_1_0_29_2_) =l= 0 ;
c16_72__hi.. 22500*x_0_1_ + 0 + (-586138.250231339) + (-5195792.624652991) - ((-0.024124082428518368) + 694940.4574728014*phi_bar_0_1_0_29_3_) =l= 0 ;
c16_73__hi.. 0 + 0 + 5265214.133580095 - ((-0.02188301704339228) + 5265214.1554631125*phi_bar_0_1_0_31_0_) =l= 0 ;
c16_74__hi.. 81912.05300578616*x_0_1_ + (-49361.38250231339)*y_0_1_ + (-15760306.35682908) - ((-0.065899664285200638) + 7564271.093299547*phi_bar_0_1_0_31_1_) =l= 0 ;
c16_75__hi.. 24000*x_0_1_ + 0 + (-5265214.133580095) + (-5542178.7996298568) - ((-0.04501688823051672) + 0.04501688823051672*phi_bar_0_1_0_31_2_) =l= 0 ;
c16_76__hi.. (-57912.05300578616)*x_0_1_ + 49361.38250231339*y_0_1_ + 10218127.557199223 - ((-0.042784325194870569) + 1954650.7681584426*phi_bar_0_1_0_31_3_) =l= 0 ;
c16_77__hi.. 0 + 0 + 5460803.5337190768 - ((-0.022695915829303186) + 5460803.5564149925*phi_bar_0_1_0_32_0_) =l= 0 ;
c16_78__hi.. 81912.05300578616*x_0_1_ + (-34361.38250231339)*y_0_1_ + (-16719101.056250464) - ((-0.06985626288487251) + 6682876.1041905126*phi_bar_0_1_0_32_1_) =l= 0 ;
c16_79__hi.. 0 + 15000*y_0_1_ + (-5460803.5337190768) + (-958794.699421384) - ((-0.026743152174031625) + 0.026743152174031625*phi_bar_0_1_0_32_2_) =l= 0 ;
c16_80__hi.. (-81912.05300578616)*x_0_1_ + 49361.38250231339*y_0_1_ + 15760306.35682908 - ((-0.065899664285200638) + 2412090.0621217205*phi_bar_0_1_0_32_3_) =l= 0 ;
c16_81__hi.. 0 + 15000*y_0_1_ + (-3860803.5337190768) + (-958794.699421384) - ((-0.02009331298779124) + 0.02009331298779124*phi_bar_0_1_0_34_0_) =l= 0 ;
c16_82__hi.. (-24000)*x_0_1_ + 0 + 5265214.133580095 + 5542178.7996298568 - ((-0.04501688823051672) + 5722653.4494449217*phi_bar_0_1_0_34_1_) =l= 0 ;
c16_83__hi.. 0 + (-15000)*y_0_1_ + 5460803.5337190768 + 958794.699421384 - ((-0.026743152174031625) + 6342198.5535278628*phi_bar_0_1_0_34_2_) =l= 0 ;
c16_84__hi.. 24000*x_0_1_ + 0 + (-3665214.133580095) + (-5542178.7996298568) - ((-0.03836704904427633) + 0.03836704904427633*phi_bar_0_1_0_34_3_) =l= 0 ;
c16_85__hi.. 0 + 0 + 8785214.133580096 - ((-0.036512663253121136) + 8785214.170092759*phi_bar_0_1_0_36_0_) =l= 0 ;
c16_86__hi.. 78912.05300578616*x_0_1_ + (-82361.38250231338)*y_0_1_ + (-12958185.668148302) - ((-0.054330222230937218) + 9332529.575330492*phi_bar_0_1_0_36_1_) =l= 0 ;
c16_87__hi.. 24000*x_0_1_ + 0 + (-8785214.133580096) + (-5542178.7996298568) - ((-0.05964653444024557) + 0.05964653444024557*phi_bar_0_1_0_36_2_) =l= 0 ;
c16_88__hi.. (-54912.05300578616)*x_0_1_ + 82361.38250231338*y_0_1_ + 7416006.8685184466 - ((-0.031233444341665282) + 2466296.2630071756*phi_bar_0_1_0_36_3_) =l= 0 ;
c16_89__hi.. 0 + 0 + 6839044.5938348016 - ((-0.028424091710330085) + 6839044.622258893*phi_bar_0_1_0_37_0_) =l= 0 ;
c16_90__hi.. 78912.05300578616*x_0_1_ + (-62861.38250231339)*y_0_1_ + (-14204618.777396102) - ((-0.059455830422159288) + 8186716.0894707739*phi_bar_0_1_0_37_1_) =l= 0 ;
c16_91__hi.. 0 + 19500*y_0_1_ + (-6839044.5938348016) + (-1246433.1092477993) - ((-0.033685498958477056) + 0.033685498958477056*phi_bar_0_1_0_37_2_) =l= 0 ;
c16_92__hi.. (-78912.05300578616)*x_0_1_ + 82361.38250231338*y_0_1_ + 12958185.668148302 - ((-0.054330222230937218) + 2923735.5569518898*phi_bar_0_1_0_37_3_) =l= 0 ;
c16_93__hi.. 0 + 19500*y_0_1_ + (-4759044.5938348006) + (-1246433.1092477993) - ((-0.025040708016364543) + 0.025040708016364543*phi_bar_0_1_0_39_0_) =l= 0 ;
c16_94__hi.. (-24000)*x_0_1_ + 0 + 8785214.133580096 + 5542178.7996298568 - ((-0.05964653444024557) + 9242653.464074567*phi_bar_0_1_0_39_1_) =l= 0 ;
c16_95__hi.. 0 + (-19500)*y_0_1_ + 6839044.5938348016 + 1246433.1092477993 - ((-0.033685498958477056) + 7984858.118505624*phi_bar_0_1_0_39_2_) =l= 0 ;
c16_96__hi.. 24000*x_0_1_ + 0 + (-6705214.133580096) + (-5542178.7996298568) - ((-0.051001743498133065) + 0.051001743498133065*phi_bar_0_1_0_39_3_) =l= 0 ;
c16_97__hi.. 0 + 0 + 2417294.5254975646 - ((-0.0027988590122053759) + 2417294.5282964236*phi_bar_0_1_1_2_0_) =l= 0 ;
c16_98__hi.. 27891.859909587285*x_0_1_ + 119455.94700919506*y_0_1_ + (-36315736.227241799) - ((-0.042190125255448185) + 0.042190125255448185*phi_bar_0_1_1_2_1_) =l= 0 ;
c16_99__hi.. 0 + 19500*y_0_1_ + (-2417294.5254975646) + (-2029058.2117536527) - ((-0.00517077751552216) + 0.00517077751552216*phi_bar_0_1_1_2_2_) =l= 0 ;
c16_100__hi.. (-27891.859909587285)*x_0_1_ + (-99955.94700919506)*y_0_1_ + 34286678.015488148 - ((-0.039818907851780036) + 27861622.216608625*phi_bar_0_1_1_2_3_) =l= 0 ;
c16_101__hi.. 0 + 0 + 12741967.680980807 - ((-0.01475325852972015) + 12741967.695734065*phi_bar_0_1_1_3_0_) =l= 0 ;
c16_102__hi.. 3891.8599095872869*x_0_1_ + 119455.94700919506*y_0_1_ + (-15762784.705770595) - ((-0.018389289890662588) + 0.018389289890662588*phi_bar_0_1_1_3_1_) =l= 0 ;
c16_103__hi.. (-24000)*x_0_1_ + 0 + (-12741967.680980807) + 20552951.52147121 - ((-0.038578235421076967) + 2726244.3502867194*phi_bar_0_1_1_3_2_) =l= 0 ;
c16_104__hi.. (-27891.859909587285)*x_0_1_ + (-119455.94700919506)*y_0_1_ + 36315736.227241799 - ((-0.042190125255448185) + 29790060.81247102*phi_bar_0_1_1_3_3_) =l= 0 ;
c16_105__hi.. 0 + 19500*y_0_1_ + (-337294.5254975648) + (-2029058.2117536527) - ((-0.0027624542086264539) + 0.0027624542086264539*phi_bar_0_1_1_4_0_) =l= 0 ;
c16_106__hi.. (-24000)*x_0_1_ + 0 + (-10661967.680980807) + 20552951.52147121 - ((-0.03616991211418126) + 4806244.3478783956*phi_bar_0_1_1_4_1_) =l= 0 ;
c16_107__hi.. 0 + (-19500)*y_0_1_ + 2417294.5254975646 + 2029058.2117536527 - ((-0.00517077751552216) + 4345733.1241595196*phi_bar_0_1_1_4_2_) =l= 0 ;
c16_108__hi.. 24000*x_0_1_ + 0 + 12741967.680980807 + (-20552951.52147121) - ((-0.038578235421076967) + 0.038578235421076967*phi_bar_0_1_1_4_3_) =l= 0 ;
c16_109__hi.. 0 + 0 + 2743240.2582281465 - ((-0.0031762545434160776) + 2743240.261404401*phi_bar_0_1_1_7_0_) =l= 0 ;
c16_110__hi.. 29391.859909587285*x_0_1_ + 89455.94700919506*y_0_1_ + (-34478667.679251216) - ((-0.040030071396547746) + 0.040030071396547746*phi_bar_0_1_1_7_1_) =l= 0 ;
c16_111__hi.. 0 + 21000*y_0_1_ + (-2743240.2582281465) + (-2185139.6126577798) - ((-0.0057306283162187688) + 0.0057306283162187688*phi_bar_0_1_1_7_2_) =l= 0 ;
c16_112__hi.. (-29391.859909587285)*x_0_1_ + (-68455.94700919506)*y_0_1_ + 32293528.066593435 - ((-0.037477247084604509) + 25713215.428170457*phi_bar_0_1_1_7_3_) =l= 0 ;
c16_113__hi.. 0 + 0 + 8945594.700919507 - ((-0.010357636640513064) + 8945594.711277144*phi_bar_0_1_1_8_0_) =l= 0 ;
c16_114__hi.. 6891.8599095872869*x_0_1_ + 89455.94700919506*y_0_1_ + (-15210275.627871955) - ((-0.017715066615153038) + 0.017715066615153038*phi_bar_0_1_1_8_1_) =l= 0 ;
c16_115__hi.. (-22500)*x_0_1_ + 0 + (-8945594.700919507) + 19268392.05137926 - ((-0.032693552476160077) + 5555854.0749202566*phi_bar_0_1_1_8_2_) =l= 0 ;
c16_116__hi.. (-29391.859909587285)*x_0_1_ + (-89455.94700919506)*y_0_1_ + 34478667.679251216 - ((-0.040030071396547746) + 27789995.45448301*phi_bar_0_1_1_8_3_) =l= 0 ;
c16_117__hi.. 0 + 21000*y_0_1_ + (-643240.2582281467) + (-2185139.6126577798) - ((-0.003299148054449065) + 0.003299148054449065*phi_bar_0_1_1_9_0_) =l= 0 ;
c16_118__hi.. (-22500)*x_0_1_ + 0 + (-6845594.700919506) + 19268392.05137926 - ((-0.030262072214390378) + 7655854.072488778*phi_bar_0_1_1_9_1_) =l= 0 ;
c16_119__hi.. 0 + (-21000)*y_0_1_ + 2743240.2582281465 + 2185139.6126577798 - ((-0.0057306283162187688) + 4820020.2877185037*phi_bar_0_1_1_9_2_) =l= 0 ;
c16_120__hi.. 22500*x_0_1_ + 0 + 8945594.700919507 + (-19268392.05137926) - ((-0.032693552476160077) + 0.032693552476160077*phi_bar_0_1_1_9_3_) =l= 0 ;
c16_121__hi.. 0 + 0 + 1859457.3273058191 - ((-0.0021529684709272125) + 1859457.3294587876*phi_bar_0_1_1_12_0_) =l= 0 ;
c16_122__hi.. 27891.859909587285*x_0_1_ + 57955.947009195064*y_0_1_ + (-29916398.79017259) - ((-0.034713105672716266) + 0.034713105672716266*phi_bar_0_1_1_12_1_) =l= 0 ;
c16_123__hi.. 0 + 15000*y_0_1_ + (-1859457.3273058191) + (-1560814.0090412714) - ((-0.003977521165786277) + 0.003977521165786277*phi_bar_0_1_1_12_2_) =l= 0 ;
c16_124__hi.. (-27891.859909587285)*x_0_1_ + (-42955.947009195064)*y_0_1_ + 28355584.78113132 - ((-0.032890751213995616) + 22224647.859475493*phi_bar_0_1_1_12_3_) =l= 0 ;
c16_125__hi.. 0 + 0 + 6568340.661042105 - ((-0.00760513841423964) + 6568340.6686472436*phi_bar_0_1_1_13_0_) =l= 0 ;
c16_126__hi.. 2391.8599095872869*x_0_1_ + 57955.947009195064*y_0_1_ + (-8078887.7986094318) - ((-0.009421283294586298) + 0.009421283294586298*phi_bar_0_1_1_13_1_) =l= 0 ;
c16_127__hi.. (-25500)*x_0_1_ + 0 + (-6568340.661042105) + 21837510.99156316 - ((-0.032919176361306257) + 9866634.614109441*phi_bar_0_1_1_13_2_) =l= 0 ;
c16_128__hi.. (-27891.859909587285)*x_0_1_ + (-57955.947009195064)*y_0_1_ + 29916398.79017259 - ((-0.034713105672716266) + 23708062.163983367*phi_bar_0_1_1_13_3_) =l= 0 ;
c16_129__hi.. 0 + 15000*y_0_1_ + (-159457.32730581914) + (-1560814.0090412714) - ((-0.0020091800014965175) + 0.0020091800014965175*phi_bar_0_1_1_14_0_) =l= 0 ;
c16_130__hi.. (-25500)*x_0_1_ + 0 + (-4868340.661042105) + 21837510.99156316 - ((-0.0309508351970165) + 11566634.6121411*phi_bar_0_1_1_14_1_) =l= 0 ;
c16_131__hi.. 0 + (-15000)*y_0_1_ + 1859457.3273058191 + 1560814.0090412714 - ((-0.003977521165786277) + 3342871.6339688618*phi_bar_0_1_1_14_2_) =l= 0 ;
c16_132__hi.. 25500*x_0_1_ + 0 + 6568340.661042105 + (-21837510.99156316) - ((-0.032919176361306257) + 0.032919176361306257*phi_bar_0_1_1_14_3_) =l= 0 ;
c16_133__hi.. 0 + 0 + 2883240.2582281465 - ((-0.0033383532275340576) + 2883240.2615664997*phi_bar_0_1_1_17_0_) =l= 0 ;
c16_134__hi.. 30891.859909587285*x_0_1_ + 30955.947009195064*y_0_1_ + (-29676052.5140822) - ((-0.03441098663216213) + 0.03441098663216213*phi_bar_0_1_1_17_1_) =l= 0 ;
c16_135__hi.. 0 + 21000*y_0_1_ + (-2883240.2582281465) + (-2185139.6126577798) - ((-0.005892727000336748) + 0.005892727000336748*phi_bar_0_1_1_17_2_) =l= 0 ;
c16_136__hi.. (-30891.859909587285)*x_0_1_ + (-9955.947009195064)*y_0_1_ + 27490912.901424423 - ((-0.031867871222837525) + 20894662.891630627*phi_bar_0_1_1_17_3_) =l= 0 ;
c16_137__hi.. 0 + 0 + 3508340.6610421049 - ((-0.0040621243185180725) + 3508340.6651042295*phi_bar_0_1_1_18_0_) =l= 0 ;
c16_138__hi.. 5391.8599095872869*x_0_1_ + 30955.947009195064*y_0_1_ + (-7838541.5225190455) - ((-0.00911221952089755) + 0.00911221952089755*phi_bar_0_1_1_18_1_) =l= 0 ;
c16_139__hi.. (-25500)*x_0_1_ + 0 + (-3508340.6610421049) + 21837510.99156316 - ((-0.029376162265584687) + 12926634.610566428*phi_bar_0_1_1_18_2_) =l= 0 ;
c16_140__hi.. (-30891.859909587285)*x_0_1_ + (-30955.947009195064)*y_0_1_ + 29676052.5140822 - ((-0.03441098663216213) + 22971442.917933468*phi_bar_0_1_1_18_3_) =l= 0 ;
c16_141__hi.. 0 + 21000*y_0_1_ + (-503240.25822814676) + (-2185139.6126577798) - ((-0.003137049370331085) + 0.003137049370331085*phi_bar_0_1_1_19_0_) =l= 0 ;
c16_142__hi.. (-25500)*x_0_1_ + 0 + (-1128340.6610421049) + 21837510.99156316 - ((-0.026620484635579027) + 15306634.60781075*phi_bar_0_1_1_19_1_) =l= 0 ;
c16_143__hi.. 0 + (-21000)*y_0_1_ + 2883240.2582281465 + 2185139.6126577798 - ((-0.005892727000336748) + 4960020.287880602*phi_bar_0_1_1_19_2_) =l= 0 ;
c16_144__hi.. 25500*x_0_1_ + 0 + 3508340.6610421049 + (-21837510.99156316) - ((-0.029376162265584687) + 0.029376162265584687*phi_bar_0_1_1_19_3_) =l= 0 ;
c16_145__hi.. 0 + 0 + 6447294.525497565 - ((-0.007464985419315807) + 6447294.53296255*phi_bar_0_1_1_22_0_) =l= 0 ;
c16_146__hi.. 74391.85990958729*x_0_1_ + 117955.94700919506*y_0_1_ + (-75980998.39918814) - ((-0.08813589545524343) + 0.08813589545524343*phi_bar_0_1_1_22_1_) =l= 0 ;
c16_147__hi.. 0 + 19500*y_0_1_ + (-6447294.525497565) + (-2029058.2117536527) - ((-0.009836903922632591) + 0.009836903922632591*phi_bar_0_1_1_22_2_) =l= 0 ;
c16_148__hi.. (-74391.85990958729)*x_0_1_ + (-98455.94700919506)*y_0_1_ + 73951940.18743449 - ((-0.08576796626134397) + 57682941.568124637*phi_bar_0_1_1_22_3_) =l= 0 ;
c16_149__hi.. 0 + 0 + 13368340.661042105 - ((-0.01547850307139868) + 13368340.676520608*phi_bar_0_1_1_23_0_) =l= 0 ;
c16_150__hi.. 48891.859909587285*x_0_1_ + 117955.94700919506*y_0_1_ + (-54143487.40762498) - ((-0.062837757059927779) + 0.062837757059927779*phi_bar_0_1_1_23_1_) =l= 0 ;
c16_151__hi.. (-25500)*x_0_1_ + 0 + (-13368340.661042105) + 21837510.99156316 - ((-0.04079254101846529) + 3066634.6219828068*phi_bar_0_1_1_23_2_) =l= 0 ;
c16_152__hi.. (-74391.85990958729)*x_0_1_ + (-117955.94700919506)*y_0_1_ + 75980998.39918814 - ((-0.08813589545524343) + 59611380.163983747*phi_bar_0_1_1_23_3_) =l= 0 ;
c16_153__hi.. 0 + 19500*y_0_1_ + (-4237294.525497565) + (-2029058.2117536527) - ((-0.007278060409055904) + 0.007278060409055904*phi_bar_0_1_1_24_0_) =l= 0 ;
c16_154__hi.. (-25500)*x_0_1_ + 0 + (-11158340.661042105) + 21837510.99156316 - ((-0.038233697504888607) + 5276634.619423963*phi_bar_0_1_1_24_1_) =l= 0 ;
c16_155__hi.. 0 + (-19500)*y_0_1_ + 6447294.525497565 + 2029058.2117536527 - ((-0.009836903922632591) + 8375733.1288256468*phi_bar_0_1_1_24_2_) =l= 0 ;
c16_156__hi.. 25500*x_0_1_ + 0 + 13368340.661042105 + (-21837510.99156316) - ((-0.04079254101846529) + 0.04079254101846529*phi_bar_0_1_1_24_3_) =l= 0 ;
c16_157__hi.. 0 + 0 + 5831348.7927669827 - ((-0.0067518140424321456) + 5831348.7995187966*phi_bar_0_1_1_27_0_) =l= 0 ;
c16_158__hi.. 72891.85990958729*x_0_1_ + 87955.94700919506*y_0_1_ + (-71574810.911013648) - ((-0.08300499922813015) + 0.08300499922813015*phi_bar_0_1_1_27_1_) =l= 0 ;
c16_159__hi.. 0 + 18000*y_0_1_ + (-5831348.7927669827) + (-1872976.8108495257) - ((-0.008941277276263025) + 0.008941277276263025*phi_bar_0_1_1_27_2_) =l= 0 ;
c16_160__hi.. (-72891.85990958729)*x_0_1_ + (-69955.94700919506)*y_0_1_ + 69701834.10016413 - ((-0.08082108868418738) + 53897691.13853219*phi_bar_0_1_1_27_3_) =l= 0 ;
c16_161__hi.. 0 + 0 + 8795594.700919507 - ((-0.010183959478958086) + 8795594.711103467*phi_bar_0_1_1_28_0_) =l= 0 ;
c16_162__hi.. 50391.859909587285*x_0_1_ + 87955.94700919506*y_0_1_ + (-52306418.859634399) - ((-0.06068023843441788) + 0.06068023843441788*phi_bar_0_1_1_28_1_) =l= 0 ;
c16_163__hi.. (-22500)*x_0_1_ + 0 + (-8795594.700919507) + 19268392.05137926 - ((-0.0325198753146051) + 5705854.0747465789*phi_bar_0_1_1_28_2_) =l= 0 ;
c16_164__hi.. (-72891.85990958729)*x_0_1_ + (-87955.94700919506)*y_0_1_ + 71574810.911013648 - ((-0.08300499922813015) + 55677788.303938717*phi_bar_0_1_1_28_3_) =l= 0 ;
c16_165__hi.. 0 + 18000*y_0_1_ + (-4031348.7927669827) + (-1872976.8108495257) - ((-0.006857151337603279) + 0.006857151337603279*phi_bar_0_1_1_29_0_) =l= 0 ;
c16_166__hi.. (-22500)*x_0_1_ + 0 + (-6995594.700919506) + 19268392.05137926 - ((-0.030435749375945353) + 7505854.072662455*phi_bar_0_1_1_29_1_) =l= 0 ;
c16_167__hi.. 0 + (-18000)*y_0_1_ + 5831348.7927669827 + 1872976.8108495257 - ((-0.008941277276263025) + 7611445.9649308855*phi_bar_0_1_1_29_2_) =l= 0 ;
c16_168__hi.. 22500*x_0_1_ + 0 + 8795594.700919507 + (-19268392.05137926) - ((-0.0325198753146051) + 0.0325198753146051*phi_bar_0_1_1_29_3_) =l= 0 ;
c16_169__hi.. 0 + 0 + 5059457.3273058198 - ((-0.0058580812507667617) + 5059457.333163901*phi_bar_0_1_1_32_0_) =l= 0 ;
c16_170__hi.. 75891.85990958729*x_0_1_ + 59455.947009195064*y_0_1_ + (-71178383.23401913) - ((-0.08252535670281685) + 0.08252535670281685*phi_bar_0_1_1_32_1_) =l= 0 ;
c16_171__hi.. 0 + 15000*y_0_1_ + (-5059457.3273058198) + (-1560814.0090412714) - ((-0.007682633945625826) + 0.007682633945625826*phi_bar_0_1_1_32_2_) =l= 0 ;
c16_172__hi.. (-75891.85990958729)*x_0_1_ + (-44455.947009195064)*y_0_1_ + 69617569.22497785 - ((-0.080708382786227037) + 53309413.322940245*phi_bar_0_1_1_32_3_) =l= 0 ;
c16_173__hi.. 0 + 0 + 6341967.680980806 - ((-0.0073430329700410529) + 6341967.6883238396*phi_bar_0_1_1_33_0_) =l= 0 ;
c16_174__hi.. 51891.859909587285*x_0_1_ + 59455.947009195064*y_0_1_ + (-50625431.712547928) - ((-0.05870791488601016) + 0.05870791488601016*phi_bar_0_1_1_33_1_) =l= 0 ;
c16_175__hi.. (-24000)*x_0_1_ + 0 + (-6341967.680980806) + 20552951.52147121 - ((-0.031168009861397866) + 9126244.342876495*phi_bar_0_1_1_33_2_) =l= 0 ;
c16_176__hi.. (-75891.85990958729)*x_0_1_ + (-59455.947009195064)*y_0_1_ + 71178383.23401913 - ((-0.08252535670281685) + 54792827.627442747*phi_bar_0_1_1_33_3_) =l= 0 ;
c16_177__hi.. 0 + 15000*y_0_1_ + (-3459457.3273058194) + (-1560814.0090412714) - ((-0.0058300775557060518) + 0.0058300775557060518*phi_bar_0_1_1_34_0_) =l= 0 ;
c16_178__hi.. (-24000)*x_0_1_ + 0 + (-4741967.680980806) + 20552951.52147121 - ((-0.029315453471478094) + 10726244.341023939*phi_bar_0_1_1_34_1_) =l= 0 ;
c16_179__hi.. 0 + (-15000)*y_0_1_ + 5059457.3273058198 + 1560814.0090412714 - ((-0.007682633945625826) + 6542871.637673974*phi_bar_0_1_1_34_2_) =l= 0 ;
c16_180__hi.. 24000*x_0_1_ + 0 + 6341967.680980806 + (-20552951.52147121) - ((-0.031168009861397866) + 0.031168009861397866*phi_bar_0_1_1_34_3_) =l= 0 ;
c16_181__hi.. 0 + 0 + 6317294.525497565 - ((-0.0073144652126348256) + 6317294.53281203*phi_bar_0_1_1_37_0_) =l= 0 ;
c16_182__hi.. 72891.85990958729*x_0_1_ + 30955.947009195064*y_0_1_ + (-65643717.67665682) - ((-0.07609712356329505) + 0.07609712356329505*phi_bar_0_1_1_37_1_) =l= 0 ;
c16_183__hi.. 0 + 19500*y_0_1_ + (-6317294.525497565) + (-2029058.2117536527) - ((-0.009686383715951608) + 0.009686383715951608*phi_bar_0_1_1_37_2_) =l= 0 ;
c16_184__hi.. (-72891.85990958729)*x_0_1_ + (-11455.947009195064)*y_0_1_ + 63614659.464903168 - ((-0.07374152357304349) + 48112375.35097909*phi_bar_0_1_1_37_3_) =l= 0 ;
c16_185__hi.. 0 + 0 + 3301967.6809808062 - ((-0.0038231758291934819) + 3301967.6848039823*phi_bar_0_1_1_38_0_) =l= 0 ;
c16_186__hi.. 48891.859909587285*x_0_1_ + 30955.947009195064*y_0_1_ + (-45090766.15518561) - ((-0.052275243979590595) + 0.052275243979590595*phi_bar_0_1_1_38_1_) =l= 0 ;
c16_187__hi.. (-24000)*x_0_1_ + 0 + (-3301967.6809808062) + 20552951.52147121 - ((-0.027648152720550299) + 12166244.339356638*phi_bar_0_1_1_38_2_) =l= 0 ;
c16_188__hi.. (-72891.85990958729)*x_0_1_ + (-30955.947009195064)*y_0_1_ + 65643717.67665682 - ((-0.07609712356329505) + 50040813.94682586*phi_bar_0_1_1_38_3_) =l= 0 ;
c16_189__hi.. 0 + 19500*y_0_1_ + (-4237294.525497565) + (-2029058.2117536527) - ((-0.007278060409055904) + 0.007278060409055904*phi_bar_0_1_1_39_0_) =l= 0 ;
c16_190__hi.. (-24000)*x_0_1_ + 0 + (-1221967.6809808065) + 20552951.52147121 - ((-0.02523982941365459) + 14246244.336948315*phi_bar_0_1_1_39_1_) =l= 0 ;
c16_191__hi.. 0 + (-19500)*y_0_1_ + 6317294.525497565 + 2029058.2117536527 - ((-0.009686383715951608) + 8245733.1286751255*phi_bar_0_1_1_39_2_) =l= 0 ;
c16_192__hi.. 24000*x_0_1_ + 0 + 3301967.6809808062 + (-20552951.52147121) - ((-0.027648152720550299) + 0.027648152720550299*phi_bar_0_1_1_39_3_) =l= 0 ;
c16_193__hi.. 0 + 0 + 2738214.1001851899 - ((-0.0033620283169951645) + 2738214.1035472183*phi_bar_0_1_2_2_0_) =l= 0 ;
c16_194__hi.. 31594.778079059884*x_0_1_ + 112435.77056213892*y_0_1_ + (-34502060.147763878) - ((-0.04250564495263357) + 0.04250564495263357*phi_bar_0_1_2_2_1_) =l= 0 ;
c16_195__hi.. 0 + 19500*y_0_1_ + (-2738214.1001851899) + (-1547678.8497222152) - ((-0.0052862385787879346) + 0.0052862385787879346*phi_bar_0_1_2_2_2_) =l= 0 ;
c16_196__hi.. (-31594.778079059884)*x_0_1_ + (-92935.770562138918)*y_0_1_ + 32954381.298041664 - ((-0.040582501603631756) + 25781033.873456825*phi_bar_0_1_2_2_3_) =l= 0 ;
c16_197__hi.. 0 + 0 + 11993148.859961484 - ((-0.014725402982331362) + 11993148.874686887*phi_bar_0_1_2_3_0_) =l= 0 ;
c16_198__hi.. 7594.7780790598827*x_0_1_ + 112435.77056213892*y_0_1_ + (-15072336.85782165) - ((-0.018644450394006855) + 0.018644450394006855*phi_bar_0_1_2_3_1_) =l= 0 ;
c16_199__hi.. (-24000)*x_0_1_ + 0 + (-11993148.859961484) + 19429723.289942227 - ((-0.03861103287787193) + 2351834.9398098579*phi_bar_0_1_2_3_2_) =l= 0 ;
c16_200__hi.. (-31594.778079059884)*x_0_1_ + (-112435.77056213892)*y_0_1_ + 34502060.147763878 - ((-0.04250564495263357) + 27228093.106839709*phi_bar_0_1_2_3_3_) =l= 0 ;
c16_201__hi.. 0 + 19500*y_0_1_ + (-658214.10018518986) + (-1547678.8497222152) - ((-0.0027323773234255453) + 0.0027323773234255453*phi_bar_0_1_2_4_0_) =l= 0 ;
c16_202__hi.. (-24000)*x_0_1_ + 0 + (-9913148.859961483) + 19429723.289942227 - ((-0.03605717162250955) + 4431834.937255996*phi_bar_0_1_2_4_1_) =l= 0 ;
c16_203__hi.. 0 + (-19500)*y_0_1_ + 2738214.1001851899 + 1547678.8497222152 - ((-0.0052862385787879346) + 4185273.3369311686*phi_bar_0_1_2_4_2_) =l= 0 ;
c16_204__hi.. 24000*x_0_1_ + 0 + 11993148.859961484 + (-19429723.289942227) - ((-0.03861103287787193) + 0.03861103287787193*phi_bar_0_1_2_4_3_) =l= 0 ;
c16_205__hi.. 0 + 0 + 3088845.954045589 - ((-0.0037925403874134148) + 3088845.9578381293*phi_bar_0_1_2_7_0_) =l= 0 ;
c16_206__hi.. 33094.778079059884*x_0_1_ + 82435.770562138918*y_0_1_ + (-33335373.46919724) - ((-0.04103883673657182) + 0.04103883673657182*phi_bar_0_1_2_7_1_) =l= 0 ;
c16_207__hi.. 0 + 21000*y_0_1_ + (-3088845.954045589) + (-1666731.0689316164) - ((-0.005864766823190243) + 0.005864766823190243*phi_bar_0_1_2_7_2_) =l= 0 ;
c16_208__hi.. (-33094.778079059884)*x_0_1_ + (-61435.770562138918)*y_0_1_ + 31668642.400265623 - ((-0.03896900675100477) + 24340038.136865497*phi_bar_0_1_2_7_3_) =l= 0 ;
c16_209__hi.. 0 + 0 + 8243577.056213892 - ((-0.010121611562239901) + 8243577.0663355039*phi_bar_0_1_2_8_0_) =l= 0 ;
c16_210__hi.. 10594.778079059883*x_0_1_ + 82435.770562138918*y_0_1_ + (-15120007.884876406) - ((-0.018666665124922589) + 0.018666665124922589*phi_bar_0_1_2_8_1_) =l= 0 ;
c16_211__hi.. (-22500)*x_0_1_ + 0 + (-8243577.056213892) + 18215365.584320836 - ((-0.03251438958930918) + 5204845.2523882836*phi_bar_0_1_2_8_2_) =l= 0 ;
c16_212__hi.. (-33094.778079059884)*x_0_1_ + (-82435.770562138918)*y_0_1_ + 33335373.46919724 - ((-0.04103883673657182) + 25898409.618968893*phi_bar_0_1_2_8_3_) =l= 0 ;
c16_213__hi.. 0 + 21000*y_0_1_ + (-988845.95404558908) + (-1666731.0689316164) - ((-0.0032863492096032168) + 0.0032863492096032168*phi_bar_0_1_2_9_0_) =l= 0 ;
c16_214__hi.. (-22500)*x_0_1_ + 0 + (-6143577.056213892) + 18215365.584320836 - ((-0.02993597197572216) + 7304845.2498098658*phi_bar_0_1_2_9_1_) =l= 0 ;
c16_215__hi.. 0 + (-21000)*y_0_1_ + 3088845.954045589 + 1666731.0689316164 - ((-0.005864766823190243) + 4647217.4399439208*phi_bar_0_1_2_9_2_) =l= 0 ;
c16_216__hi.. 22500*x_0_1_ + 0 + 8243577.056213892 + (-18215365.584320836) - ((-0.03251438958930918) + 0.03251438958930918*phi_bar_0_1_2_9_3_) =l= 0 ;
c16_217__hi.. 0 + 0 + 2106318.538603992 - ((-0.0025861756284578188) + 2106318.5411901679*phi_bar_0_1_2_12_0_) =l= 0 ;
c16_218__hi.. 31594.778079059884*x_0_1_ + 50935.770562138918*y_0_1_ + (-29620919.160178434) - ((-0.036442689259595984) + 0.036442689259595984*phi_bar_0_1_2_12_1_) =l= 0 ;
c16_219__hi.. 0 + 15000*y_0_1_ + (-2106318.538603992) + (-1190522.1920940117) - ((-0.0040663373682984106) + 0.0040663373682984106*phi_bar_0_1_2_12_2_) =l= 0 ;
c16_220__hi.. (-31594.778079059884)*x_0_1_ + (-35935.770562138918)*y_0_1_ + 28430396.96808442 - ((-0.034966101542494188) + 21551168.422035035*phi_bar_0_1_2_12_3_) =l= 0 ;
c16_221__hi.. 0 + 0 + 5772720.663709077 - ((-0.0070878498274406076) + 5772720.670796927*phi_bar_0_1_2_13_0_) =l= 0 ;
c16_222__hi.. 6094.7780790598827*x_0_1_ + 50935.770562138918*y_0_1_ + (-8976838.164614815) - ((-0.011084908655090523) + 0.011084908655090523*phi_bar_0_1_2_13_1_) =l= 0 ;
c16_223__hi.. (-25500)*x_0_1_ + 0 + (-5772720.663709077) + 20644080.995563615 - ((-0.032466331591452464) + 9468824.614990079*phi_bar_0_1_2_13_2_) =l= 0 ;
c16_224__hi.. (-31594.778079059884)*x_0_1_ + (-50935.770562138918)*y_0_1_ + 29620919.160178434 - ((-0.036442689259595984) + 22664290.909249887*phi_bar_0_1_2_13_3_) =l= 0 ;
c16_225__hi.. 0 + 15000*y_0_1_ + (-406318.53860399214) + (-1190522.1920940117) - ((-0.0019790469192041507) + 0.0019790469192041507*phi_bar_0_1_2_14_0_) =l= 0 ;
c16_226__hi.. (-25500)*x_0_1_ + 0 + (-4072720.663709077) + 20644080.995563615 - ((-0.030379041142358204) + 11168824.61290279*phi_bar_0_1_2_14_1_) =l= 0 ;
c16_227__hi.. 0 + (-15000)*y_0_1_ + 2106318.538603992 + 1190522.1920940117 - ((-0.0040663373682984106) + 3219441.028408591*phi_bar_0_1_2_14_2_) =l= 0 ;
c16_228__hi.. 25500*x_0_1_ + 0 + 5772720.663709077 + (-20644080.995563615) - ((-0.032466331591452464) + 0.032466331591452464*phi_bar_0_1_2_14_3_) =l= 0 ;
c16_229__hi.. 0 + 0 + 3228845.954045589 - ((-0.003964434894985883) + 3228845.9580100239*phi_bar_0_1_2_17_0_) =l= 0 ;
c16_230__hi.. 34594.778079059884*x_0_1_ + 23935.770562138918*y_0_1_ + (-29906694.625651985) - ((-0.036771627217104849) + 0.036771627217104849*phi_bar_0_1_2_17_1_) =l= 0 ;
c16_231__hi.. 0 + 21000*y_0_1_ + (-3228845.954045589) + (-1666731.0689316164) - ((-0.006036661330762711) + 0.006036661330762711*phi_bar_0_1_2_17_2_) =l= 0 ;
c16_232__hi.. (-34594.778079059884)*x_0_1_ + (-2935.7705621389177)*y_0_1_ + 28239963.556720369 - ((-0.034716161827096234) + 20895421.923305955*phi_bar_0_1_2_17_3_) =l= 0 ;
c16_233__hi.. 0 + 0 + 2712720.663709077 - ((-0.00333072701907094) + 2712720.667039804*phi_bar_0_1_2_18_0_) =l= 0 ;
c16_234__hi.. 9094.778079059882*x_0_1_ + 23935.770562138918*y_0_1_ + (-9262613.630088372) - ((-0.011404241678794768) + 0.011404241678794768*phi_bar_0_1_2_18_1_) =l= 0 ;
c16_235__hi.. (-25500)*x_0_1_ + 0 + (-2712720.663709077) + 20644080.995563615 - ((-0.028709208783082796) + 12528824.611232957*phi_bar_0_1_2_18_2_) =l= 0 ;
c16_236__hi.. (-34594.778079059884)*x_0_1_ + (-23935.770562138918)*y_0_1_ + 29906694.625651985 - ((-0.036771627217104849) + 22453793.405394986*phi_bar_0_1_2_18_3_) =l= 0 ;
c16_237__hi.. 0 + 21000*y_0_1_ + (-848845.95404558908) + (-1666731.0689316164) - ((-0.003114454702030748) + 0.003114454702030748*phi_bar_0_1_2_19_0_) =l= 0 ;
c16_238__hi.. (-25500)*x_0_1_ + 0 + (-332720.66370907705) + 20644080.995563615 - ((-0.025787002154350834) + 14908824.60831075*phi_bar_0_1_2_19_1_) =l= 0 ;
c16_239__hi.. 0 + (-21000)*y_0_1_ + 3228845.954045589 + 1666731.0689316164 - ((-0.006036661330762711) + 4787217.440115816*phi_bar_0_1_2_19_2_) =l= 0 ;
c16_240__hi.. 25500*x_0_1_ + 0 + 2712720.663709077 + (-20644080.995563615) - ((-0.028709208783082796) + 0.028709208783082796*phi_bar_0_1_2_19_3_) =l= 0 ;
c16_241__hi.. 0 + 0 + 6768214.100185189 - ((-0.008310134499259791) + 6768214.1084953239*phi_bar_0_1_2_22_0_) =l= 0 ;
c16_242__hi.. 78094.77807905987*x_0_1_ + 110935.77056213892*y_0_1_ + (-72028096.802817538) - ((-0.088603961760115979) + 0.088603961760115979*phi_bar_0_1_2_22_1_) =l= 0 ;
c16_243__hi.. 0 + 19500*y_0_1_ + (-6768214.100185189) + (-1547678.8497222152) - ((-0.010234344761052562) + 0.010234344761052562*phi_bar_0_1_2_22_2_) =l= 0 ;
c16_244__hi.. (-78094.77807905987)*x_0_1_ + (-91435.770562138918)*y_0_1_ + 70480417.95309531 - ((-0.08668476073685442) + 53463127.708233349*phi_bar_0_1_2_22_3_) =l= 0 ;
c16_245__hi.. 0 + 0 + 12572720.663709078 - ((-0.015437011623817649) + 12572720.67914609*phi_bar_0_1_2_23_0_) =l= 0 ;
c16_246__hi.. 52594.778079059884*x_0_1_ + 110935.77056213892*y_0_1_ + (-51384015.807253927) - ((-0.06324095657920188) + 0.06324095657920188*phi_bar_0_1_2_23_1_) =l= 0 ;
c16_247__hi.. (-25500)*x_0_1_ + 0 + (-12572720.663709078) + 20644080.995563615 - ((-0.040815493387829506) + 2668824.6233392418*phi_bar_0_1_2_23_2_) =l= 0 ;
c16_248__hi.. (-78094.77807905987)*x_0_1_ + (-110935.77056213892)*y_0_1_ + 72028096.802817538 - ((-0.088603961760115979) + 54910186.941612288*phi_bar_0_1_2_23_3_) =l= 0 ;
c16_249__hi.. 0 + 19500*y_0_1_ + (-4558214.100185189) + (-1547678.8497222152) - ((-0.0075208671772300228) + 0.0075208671772300228*phi_bar_0_1_2_24_0_) =l= 0 ;
c16_250__hi.. (-25500)*x_0_1_ + 0 + (-10362720.663709078) + 20644080.995563615 - ((-0.038102015804006968) + 4878824.620625764*phi_bar_0_1_2_24_1_) =l= 0 ;
c16_251__hi.. 0 + (-19500)*y_0_1_ + 6768214.100185189 + 1547678.8497222152 - ((-0.010234344761052562) + 8215273.3418792738*phi_bar_0_1_2_24_2_) =l= 0 ;
c16_252__hi.. 25500*x_0_1_ + 0 + 12572720.663709078 + (-20644080.995563615) - ((-0.040815493387829506) + 0.040815493387829506*phi_bar_0_1_2_24_3_) =l= 0 ;
c16_253__hi.. 0 + 0 + 6127582.2463247906 - ((-0.0075235552345842855) + 6127582.253848346*phi_bar_0_1_2_27_0_) =l= 0 ;
c16_254__hi.. 76594.77807905987*x_0_1_ + 80935.770562138918*y_0_1_ + (-68432694.71300812) - ((-0.08415970796644925) + 0.08415970796644925*phi_bar_0_1_2_27_1_) =l= 0 ;
c16_255__hi.. 0 + 18000*y_0_1_ + (-6127582.2463247906) + (-1428626.630512814) - ((-0.009299749322392995) + 0.009299749322392995*phi_bar_0_1_2_27_2_) =l= 0 ;
c16_256__hi.. (-76594.77807905987)*x_0_1_ + (-62935.770562138918)*y_0_1_ + 67004068.082495309 - ((-0.082390514169010387) + 50451633.495963894*phi_bar_0_1_2_27_3_) =l= 0 ;
c16_257__hi.. 0 + 0 + 8093577.056213892 - ((-0.009937438875555114) + 8093577.066151331*phi_bar_0_1_2_28_0_) =l= 0 ;
c16_258__hi.. 54094.778079059884*x_0_1_ + 80935.770562138918*y_0_1_ + (-50217329.12868729) - ((-0.06177726310624913) + 0.06177726310624913*phi_bar_0_1_2_28_1_) =l= 0 ;
c16_259__hi.. (-22500)*x_0_1_ + 0 + (-8093577.056213892) + 18215365.584320836 - ((-0.0323302169026244) + 5354845.2522041108*phi_bar_0_1_2_28_2_) =l= 0 ;
c16_260__hi.. (-76594.77807905987)*x_0_1_ + (-80935.770562138918)*y_0_1_ + 68432694.71300812 - ((-0.08415970796644925) + 51787380.48061899*phi_bar_0_1_2_28_3_) =l= 0 ;
c16_261__hi.. 0 + 18000*y_0_1_ + (-4327582.2463247906) + (-1428626.630512814) - ((-0.007089677082175544) + 0.007089677082175544*phi_bar_0_1_2_29_0_) =l= 0 ;
c16_262__hi.. (-22500)*x_0_1_ + 0 + (-6293577.056213892) + 18215365.584320836 - ((-0.030120144662406947) + 7154845.2499940386*phi_bar_0_1_2_29_1_) =l= 0 ;
c16_263__hi.. 0 + (-18000)*y_0_1_ + 6127582.2463247906 + 1428626.630512814 - ((-0.009299749322392995) + 7463329.238510454*phi_bar_0_1_2_29_2_) =l= 0 ;
c16_264__hi.. 22500*x_0_1_ + 0 + 8093577.056213892 + (-18215365.584320836) - ((-0.0323302169026244) + 0.0323302169026244*phi_bar_0_1_2_29_3_) =l= 0 ;
c16_265__hi.. 0 + 0 + 5306318.538603992 - ((-0.0065151929443999545) + 5306318.545119185*phi_bar_0_1_2_32_0_) =l= 0 ;
c16_266__hi.. 79594.77807905987*x_0_1_ + 52435.770562138918*y_0_1_ + (-68599417.95927228) - ((-0.08434462282301716) + 0.08434462282301716*phi_bar_0_1_2_32_1_) =l= 0 ;
c16_267__hi.. 0 + 15000*y_0_1_ + (-5306318.538603992) + (-1190522.1920940117) - ((-0.007995354684240547) + 0.007995354684240547*phi_bar_0_1_2_32_2_) =l= 0 ;
c16_268__hi.. (-79594.77807905987)*x_0_1_ + (-37435.770562138918)*y_0_1_ + 67408895.76717826 - ((-0.08287384709491063) + 50352448.240837209*phi_bar_0_1_2_32_3_) =l= 0 ;
c16_269__hi.. 0 + 0 + 5593148.8599614836 - ((-0.00686736835044709) + 5593148.866828852*phi_bar_0_1_2_33_0_) =l= 0 ;
c16_270__hi.. 55594.778079059884*x_0_1_ + 52435.770562138918*y_0_1_ + (-49169694.66933005) - ((-0.060465263842536796) + 0.060465263842536796*phi_bar_0_1_2_33_1_) =l= 0 ;
c16_271__hi.. (-24000)*x_0_1_ + 0 + (-5593148.8599614836) + 19429723.289942227 - ((-0.03075299824598766) + 8751834.931951822*phi_bar_0_1_2_33_2_) =l= 0 ;
c16_272__hi.. (-79594.77807905987)*x_0_1_ + (-52435.770562138918)*y_0_1_ + 68599417.95927228 - ((-0.08434462282301716) + 51465570.72804625*phi_bar_0_1_2_33_3_) =l= 0 ;
c16_273__hi.. 0 + 15000*y_0_1_ + (-3706318.538603992) + (-1190522.1920940117) - ((-0.006030846026269479) + 0.006030846026269479*phi_bar_0_1_2_34_0_) =l= 0 ;
c16_274__hi.. (-24000)*x_0_1_ + 0 + (-3993148.8599614836) + 19429723.289942227 - ((-0.028788489588016598) + 10351834.929987315*phi_bar_0_1_2_34_1_) =l= 0 ;
c16_275__hi.. 0 + (-15000)*y_0_1_ + 5306318.538603992 + 1190522.1920940117 - ((-0.007995354684240547) + 6419441.0323376087*phi_bar_0_1_2_34_2_) =l= 0 ;
c16_276__hi.. 24000*x_0_1_ + 0 + 5593148.8599614836 + (-19429723.289942227) - ((-0.03075299824598766) + 0.03075299824598766*phi_bar_0_1_2_34_3_) =l= 0 ;
c16_277__hi.. 0 + 0 + 6638214.100185189 - ((-0.008150518170799642) + 6638214.108335707*phi_bar_0_1_2_37_0_) =l= 0 ;
c16_278__hi.. 76594.77807905987*x_0_1_ + 23935.770562138918*y_0_1_ + (-63908710.383050874) - ((-0.07856678876199968) + 0.07856678876199968*phi_bar_0_1_2_37_1_) =l= 0 ;
c16_279__hi.. 0 + 19500*y_0_1_ + (-6638214.100185189) + (-1547678.8497222152) - ((-0.010074728432592411) + 0.010074728432592411*phi_bar_0_1_2_37_2_) =l= 0 ;
c16_280__hi.. (-76594.77807905987)*x_0_1_ + (-4435.7705621389177)*y_0_1_ + 62361031.53332866 - ((-0.076662193492034639) + 46110455.79585634*phi_bar_0_1_2_37_3_) =l= 0 ;
c16_281__hi.. 0 + 0 + 2553148.8599614836 - ((-0.0031348019003020603) + 2553148.8630962856*phi_bar_0_1_2_38_0_) =l= 0 ;
c16_282__hi.. 52594.778079059884*x_0_1_ + 23935.770562138918*y_0_1_ + (-44478987.093108654) - ((-0.054683046756013279) + 0.054683046756013279*phi_bar_0_1_2_38_1_) =l= 0 ;
c16_283__hi.. (-24000)*x_0_1_ + 0 + (-2553148.8599614836) + 19429723.289942227 - ((-0.027020431795842632) + 11791834.928219257*phi_bar_0_1_2_38_2_) =l= 0 ;
c16_284__hi.. (-76594.77807905987)*x_0_1_ + (-23935.770562138918)*y_0_1_ + 63908710.383050874 - ((-0.07856678876199968) + 47557515.029220678*phi_bar_0_1_2_38_3_) =l= 0 ;
c16_285__hi.. 0 + 19500*y_0_1_ + (-4558214.100185189) + (-1547678.8497222152) - ((-0.0075208671772300228) + 0.0075208671772300228*phi_bar_0_1_2_39_0_) =l= 0 ;
c16_286__hi.. (-24000)*x_0_1_ + 0 + (-473148.85996148369) + 19429723.289942227 - ((-0.024466570540480244) + 13871834.925665395*phi_bar_0_1_2_39_1_) =l= 0 ;
c16_287__hi.. 0 + (-19500)*y_0_1_ + 6638214.100185189 + 1547678.8497222152 - ((-0.010074728432592411) + 8085273.341719657*phi_bar_0_1_2_39_2_) =l= 0 ;
c16_288__hi.. 24000*x_0_1_ + 0 + 2553148.8599614836 + (-19429723.289942227) - ((-0.027020431795842632) + 0.027020431795842632*phi_bar_0_1_2_39_3_) =l= 0 ;
c17_19_1__hi.. beta_0_1_0_2_ - (5 - (phi_bar_0_1_0_2_0_ + phi_bar_0_1_0_2_1_ + phi_bar_0_1_0_2_2_ + phi_bar_0_1_0_2_3_ + omega_0_1_0_2_)) =l= 0 ;
c17_19_2__hi.. 5 - (phi_bar_0_1_0_2_0_ + phi_bar_0_1_0_2_1_ + phi_bar_0_1_0_2_2_ + phi_bar_0_1_0_2_3_ + omega_0_1_0_2_) + (-5)*beta_0_1_0_2_ =l= 0 ;
c17_19_3__hi.. beta_0_1_0_3_ - (5 - (phi_bar_0_1_0_3_0_ + phi_bar_0_1_0_3_1_ + phi_bar_0_1_0_3_2_ + phi_bar_0_1_0_3_3_ + omega_0_1_0_3_)) =l= 0 ;
c17_19_4__hi.. 5 - (phi_bar_0_1_0_3_0_ + phi_bar_0_1_0_3_1_ + phi_bar_0_1_0_3_2_ + phi_bar_0_1_0_3_3_ + omega_0_1_0_3_) + (-5)*beta_0_1_0_3_ =l= 0 ;
c17_19_5__hi.. beta_0_1_0_4_ - (5 - (phi_bar_0_1_0_4_0_ + phi_bar_0_1_0_4_1_ + phi_bar_0_1_0_4_2_ + phi_bar_0_1_0_4_3_ + omega_0_1_0_4_)) =l= 0 ;
c17_19_6__hi.. 5 - (phi_bar_0_1_0_4_0_ + phi_bar_0_1_0_4_1_ + phi_bar_0_1_0_4_2_ + phi_bar_0_1_0_4_3_ + omega_0_1_0_4_) + (-5)*beta_0_1_0_4_ =l= 0 ;
c17_19_7__hi.. beta_0_1_0_6_ - (5 - (phi_bar_0_1_0_6_0_ + phi_bar_0_1_0_6_1_ + phi_bar_0_1_0_6_2_ + phi_bar_0_1_0_6_3_ + omega_0_1_0_6_)) =l= 0 ;
c17_19_8__hi.. 5 - (phi_bar_0_1_0_6_0_ + phi_bar_0_1_0_6_1_ + phi_bar_0_1_0_6_2_ + phi_bar_0_1_0_6_3_ + omega_0_1_0_6_) + (-5)*beta_0_1_0_6_ =l= 0 ;
c17_19_9__hi.. beta_0_1_0_7_ - (5 - (phi_bar_0_1_0_7_0_ + phi_bar_0_1_0_7_1_ + phi_bar_0_1_0_7_2_ + phi_bar_0_1_0_7_3_ + omega_0_1_0_7_)) =l= 0 ;
c17_19_10__hi.. 5 - (phi_bar_0_1_0_7_0_ + phi_bar_0_1_0_7_1_ + phi_bar_0_1_0_7_2_ + phi_bar_0_1_0_7_3_ + omega_0_1_0_7_) + (-5)*beta_0_1_0_7_ =l= 0 ;
c17_19_11__hi.. beta_0_1_0_9_ - (5 - (phi_bar_0_1_0_9_0_ + phi_bar_0_1_0_9_1_ + phi_bar_0_1_0_9_2_ + phi_bar_0_1_0_9_3_ + omega_0_1_0_9_)) =l= 0 ;
c17_19_12__hi.. 5 - (phi_bar_0_1_0_9_0_ + phi_bar_0_1_0_9_1_ + phi_bar_0_1_0_9_2_ + phi_bar_0_1_0_9_3_ + omega_0_1_0_9_) + (-5)*beta_0_1_0_9_ =l= 0 ;
c17_19_13__hi.. beta_0_1_0_11_ - (5 - (phi_bar_0_1_0_11_0_ + phi_bar_0_1_0_11_1_ + phi_bar_0_1_0_11_2_ + phi_bar_0_1_0_11_3_ + omega_0_1_0_11_)) =l= 0 ;
c17_19_14__hi.. 5 - (phi_bar_0_1_0_11_0_ + phi_bar_0_1_0_11_1_ + phi_bar_0_1_0_11_2_ + phi_bar_0_1_0_11_3_ + omega_0_1_0_11_) + (-5)*beta_0_1_0_11_ =l= 0 ;
c17_19_15__hi.. beta_0_1_0_12_ - (5 - (phi_bar_0_1_0_12_0_ + phi_bar_0_1_0_12_1_ + phi_bar_0_1_0_12_2_ + phi_bar_0_1_0_12_3_ + omega_0_1_0_12_)) =l= 0 ;
c17_19_16__hi.. 5 - (phi_bar_0_1_0_12_0_ + phi_bar_0_1_0_12_1_ + phi_bar_0_1_0_12_2_ + phi_bar_0_1_0_12_3_ + omega_0_1_0_12_) + (-5)*beta_0_1_0_12_ =l= 0 ;
c17_19_17__hi.. beta_0_1_0_14_ - (5 - (phi_bar_0_1_0_14_0_ + phi_bar_0_1_0_14_1_ + phi_bar_0_1_0_14_2_ + phi_bar_0_1_0_14_3_ + omega_0_1_0_14_)) =l= 0 ;
c17_19_18__hi.. 5 - (phi_bar_0_1_0_14_0_ + phi_bar_0_1_0_14_1_ + phi_bar_0_1_0_14_2_ + phi_bar_0_1_0_14_3_ + omega_0_1_0_14_) + (-5)*beta_0_1_0_14_ =l= 0 ;
c17_19_19__hi.. beta_0_1_0_16_ - (5 - (phi_bar_0_1_0_16_0_ + phi_bar_0_1_0_16_1_ + phi_bar_0_1_0_16_2_ + phi_bar_0_1_0_16_3_ + omega_0_1_0_16_)) =l= 0 ;
c17_19_20__hi.. 5 - (phi_bar_0_1_0_16_0_ + phi_bar_0_1_0_16_1_ + phi_bar_0_1_0_16_2_ + phi_bar_0_1_0_16_3_ + omega_0_1_0_16_) + (-5)*beta_0_1_0_16_ =l= 0 ;
c17_19_21__hi.. beta_0_1_0_17_ - (5 - (phi_bar_0_1_0_17_0_ + phi_bar_0_1_0_17_1_ + phi_bar_0_1_0_17_2_ + phi_bar_0_1_0_17_3_ + omega_0_1_0_17_)) =l= 0 ;
c17_19_22__hi.. 5 - (phi_bar_0_1_0_17_0_ + phi_bar_0_1_0_17_1_ + phi_bar_0_1_0_17_2_ + phi_bar_0_1_0_17_3_ + omega_0_1_0_17_) + (-5)*beta_0_1_0_17_ =l= 0 ;
c17_19_23__hi.. beta_0_1_0_19_ - (5 - (phi_bar_0_1_0_19_0_ + phi_bar_0_1_0_19_1_ + phi_bar_0_1_0_19_2_ + phi_bar_0_1_0_19_3_ + omega_0_1_0_19_)) =l= 0 ;
c17_19_24__hi.. 5 - (phi_bar_0_1_0_19_0_ + phi_bar_0_1_0_19_1_ + phi_bar_0_1_0_19_2_ + phi_bar_0_1_0_19_3_ + omega_0_1_0_19_) + (-5)*beta_0_1_0_19_ =l= 0 ;
c17_19_25__hi.. beta_0_1_0_22_ - (5 - (phi_bar_0_1_0_22_0_ + phi_bar_0_1_0_22_1_ + phi_bar_0_1_0_22_2_ + phi_bar_0_1_0_22_3_ + omega_0_1_0_22_)) =l= 0 ;
c17_19_26__hi.. 5 - (phi_bar_0_1_0_22_0_ + phi_bar_0_1_0_22_1_ + phi_bar_0_1_0_22_2_ + phi_bar_0_1_0_22_3_ + omega_0_1_0_22_) + (-5)*beta_0_1_0_22_ =l= 0 ;
c17_19_27__hi.. beta_0_1_0_23_ - (5 - (phi_bar_0_1_0_23_0_ + phi_bar_0_1_0_23_1_ + phi_bar_0_1_0_23_2_ + phi_bar_0_1_0_23_3_ + omega_0_1_0_23_)) =l= 0 ;
c17_19_28__hi.. 5 - (phi_bar_0_1_0_23_0_ + phi_bar_0_1_0_23_1_ + phi_bar_0_1_0_23_2_ + phi_bar_0_1_0_23_3_ + omega_0_1_0_23_) + (-5)*beta_0_1_0_23_ =l= 0 ;
c17_19_29__hi.. beta_0_1_0_24_ - (5 - (phi_bar_0_1_0_24_0_ + phi_bar_0_1_0_24_1_ + phi_bar_0_1_0_24_2_ + phi_bar_0_1_0_24_3_ + omega_0_1_0_24_)) =l= 0 ;
c17_19_30__hi.. 5 - (phi_bar_0_1_0_24_0_ + phi_bar_0_1_0_24_1_ + phi_bar_0_1_0_24_2_ + phi_bar_0_1_0_24_3_ + omega_0_1_0_24_) + (-5)*beta_0_1_0_24_ =l= 0 ;
c17_19_31__hi.. beta_0_1_0_26_ - (5 - (phi_bar_0_1_0_26_0_ + phi_bar_0_1_0_26_1_ + phi_bar_0_1_0_26_2_ + phi_bar_0_1_0_26_3_ + omega_0_1_0_26_)) =l= 0 ;
c17_19_32__hi.. 5 - (phi_bar_0_1_0_26_0_ + phi_bar_0_1_0_26_1_ + phi_bar_0_1_0_26_2_ + phi_bar_0_1_0_26_3_ + omega_0_1_0_26_) + (-5)*beta_0_1_0_26_ =l= 0 ;
c17_19_33__hi.. beta_0_1_0_27_ - (5 - (phi_bar_0_1_0_27_0_ + phi_bar_0_1_0_27_1_ + phi_bar_0_1_0_27_2_ + phi_bar_0_1_0_27_3_ + omega_0_1_0_27_)) =l= 0 ;
c17_19_34__hi.. 5 - (phi_bar_0_1_0_27_0_ + phi_bar_0_1_0_27_1_ + phi_bar_0_1_0_27_2_ + phi_bar_0_1_0_27_3_ + omega_0_1_0_27_) + (-5)*beta_0_1_0_27_ =l= 0 ;
c17_19_35__hi.. beta_0_1_0_29_ - (5 - (phi_bar_0_1_0_29_0_ + phi_bar_0_1_0_29_1_ + phi_bar_0_1_0_29_2_ + phi_bar_0_1_0_29_3_ + omega_0_1_0_29_)) =l= 0 ;
c17_19_36__hi.. 5 - (phi_bar_0_1_0_29_0_ + phi_bar_0_1_0_29_1_ + phi_bar_0_1_0_29_2_ + phi_bar_0_1_0_29_3_ + omega_0_1_0_29_) + (-5)*beta_0_1_0_29_ =l= 0 ;
c17_19_37__hi.. beta_0_1_0_31_ - (5 - (phi_bar_0_1_0_31_0_ + phi_bar_0_1_0_31_1_ + phi_bar_0_1_0_31_2_ + phi_bar_0_1_0_31_3_ + omega_0_1_0_31_)) =l= 0 ;
c17_19_38__hi.. 5 - (phi_bar_0_1_0_31_0_ + phi_bar_0_1_0_31_1_ + phi_bar_0_1_0_31_2_ + phi_bar_0_1_0_31_3_ + omega_0_1_0_31_) + (-5)*beta_0_1_0_31_ =l= 0 ;
c17_19_39__hi.. beta_0_1_0_32_ - (5 - (phi_bar_0_1_0_32_0_ + phi_bar_0_1_0_32_1_ + phi_bar_0_1_0_32_2_ + phi_bar_0_1_0_32_3_ + omega_0_1_0_32_)) =l= 0 ;
c17_19_40__hi.. 5 - (phi_bar_0_1_0_32_0_ + phi_bar_0_1_0_32_1_ + phi_bar_0_1_0_32_2_ + phi_bar_0_1_0_32_3_ + omega_0_1_0_32_) + (-5)*beta_0_1_0_32_ =l= 0 ;
c17_19_41__hi.. beta_0_1_0_34_ - (5 - (phi_bar_0_1_0_34_0_ + phi_bar_0_1_0_34_1_ + phi_bar_0_1_0_34_2_ + phi_bar_0_1_0_34_3_ + omega_0_1_0_34_)) =l= 0 ;
c17_19_42__hi.. 5 - (phi_bar_0_1_0_34_0_ + phi_bar_0_1_0_34_1_ + phi_bar_0_1_0_34_2_ + phi_bar_0_1_0_34_3_ + omega_0_1_0_34_) + (-5)*beta_0_1_0_34_ =l= 0 ;
c17_19_43__hi.. beta_0_1_0_36_ - (5 - (phi_bar_0_1_0_36_0_ + phi_bar_0_1_0_36_1_ + phi_bar_0_1_0_36_2_ + phi_bar_0_1_0_36_3_ + omega_0_1_0_36_)) =l= 0 ;
c17_19_44__hi.. 5 - (phi_bar_0_1_0_36_0_ + phi_bar_0_1_0_36_1_ + phi_bar_0_1_0_36_2_ + phi_bar_0_1_0_36_3_ + omega_0_1_0_36_) + (-5)*beta_0_1_0_36_ =l= 0 ;
c17_19_45__hi.. beta_0_1_0_37_ - (5 - (phi_bar_0_1_0_37_0_ + phi_bar_0_1_0_37_1_ + phi_bar_0_1_0_37_2_ + phi_bar_0_1_0_37_3_ + omega_0_1_0_37_)) =l= 0 ;
c17_19_46__hi.. 5 - (phi_bar_0_1_0_37_0_ + phi_bar_0_1_0_37_1_ + phi_bar_0_1_0_37_2_ + phi_bar_0_1_0_37_3_ + omega_0_1_0_37_) + (-5)*beta_0_1_0_37_ =l= 0 ;
c17_19_47__hi.. beta_0_1_0_39_ - (5 - (phi_bar_0_1_0_39_0_ + phi_bar_0_1_0_39_1_ + phi_bar_0_1_0_39_2_ + phi_bar_0_1_0_39_3_ + omega_0_1_0_39_)) =l= 0 ;
c17_19_48__hi.. 5 - (phi_bar_0_1_0_39_0_ + phi_bar_0_1_0_39_1_ + phi_bar_0_1_0_39_2_ + phi_bar_0_1_0_39_3_ + omega_0_1_0_39_) + (-5)*beta_0_1_0_39_ =l= 0 ;
c17_19_49__hi.. beta_0_1_1_2_ - (5 - (phi_bar_0_1_1_2_0_ + phi_bar_0_1_1_2_1_ + phi_bar_0_1_1_2_2_ + phi_bar_0_1_1_2_3_ + omega_0_1_1_2_)) =l= 0 ;
c17_19_50__hi.. 5 - (phi_bar_0_1_1_2_0_ + phi_bar_0_1_1_2_1_ + phi_bar_0_1_1_2_2_ + phi_bar_0_1_1_2_3_ + omega_0_1_1_2_) + (-5)*beta_0_1_1_2_ =l= 0 ;
c17_19_51__hi.. beta_0_1_1_3_ - (5 - (phi_bar_0_1_1_3_0_ + phi_bar_0_1_1_3_1_ + phi_bar_0_1_1_3_2_ + phi_bar_0_1_1_3_3_ + omega_0_1_1_3_)) =l= 0 ;
c17_19_52__hi.. 5 - (phi_bar_0_1_1_3_0_ + phi_bar_0_1_1_3_1_ + phi_bar_0_1_1_3_2_ + phi_bar_0_1_1_3_3_ + omega_0_1_1_3_) + (-5)*beta_0_1_1_3_ =l= 0 ;
c17_19_53__hi.. beta_0_1_1_4_ - (5 - (phi_bar_0_1_1_4_0_ + phi_bar_0_1_1_4_1_ + phi_bar_0_1_1_4_2_ + phi_bar_0_1_1_4_3_ + omega_0_1_1_4_)) =l= 0 ;
c17_19_54__hi.. 5 - (phi_bar_0_1_1_4_0_ + phi_bar_0_1_1_4_1_ + phi_bar_0_1_1_4_2_ + phi_bar_0_1_1_4_3_ + omega_0_1_1_4_) + (-5)*beta_0_1_1_4_ =l= 0 ;
c17_19_55__hi.. beta_0_1_1_7_ - (5 - (phi_bar_0_1_1_7_0_ + phi_bar_0_1_1_7_1_ + phi_bar_0_1_1_7_2_ + phi_bar_0_1_1_7_3_ + omega_0_1_1_7_)) =l= 0 ;
c17_19_56__hi.. 5 - (phi_bar_0_1_1_7_0_ + phi_bar_0_1_1_7_1_ + phi_bar_0_1_1_7_2_ + phi_bar_0_1_1_7_3_ + omega_0_1_1_7_) + (-5)*beta_0_1_1_7_ =l= 0 ;
c17_19_57__hi.. beta_0_1_1_8_ - (5 - (phi_bar_0_1_1_8_0_ + phi_bar_0_1_1_8_1_ + phi_bar_0_1_1_8_2_ + phi_bar_0_1_1_8_3_ + omega_0_1_1_8_)) =l= 0 ;
c17_19_58__hi.. 5 - (phi_bar_0_1_1_8_0_ + phi_bar_0_1_1_8_1_ + phi_bar_0_1_1_8_2_ + phi_bar_0_1_1_8_3_ + omega_0_1_1_8_) + (-5)*beta_0_1_1_8_ =l= 0 ;
c17_19_59__hi.. beta_0_1_1_9_ - (5 - (phi_bar_0_1_1_9_0_ + phi_bar_0_1_1_9_1_ + phi_bar_0_1_1_9_2_ + phi_bar_0_1_1_9_3_ + omega_0_1_1_9_)) =l= 0 ;
c17_19_60__hi.. 5 - (phi_bar_0_1_1_9_0_ + phi_bar_0_1_1_9_1_ + phi_bar_0_1_1_9_2_ + phi_bar_0_1_1_9_3_ + omega_0_1_1_9_) + (-5)*beta_0_1_1_9_ =l= 0 ;
c17_19_61__hi.. beta_0_1_1_12_ - (5 - (phi_bar_0_1_1_12_0_ + phi_bar_0_1_1_12_1_ + phi_bar_0_1_1_12_2_ + phi_bar_0_1_1_12_3_ + omega_0_1_1_12_)) =l= 0 ;
c17_19_62__hi.. 5 - (phi_bar_0_1_1_12_0_ + phi_bar_0_1_1_12_1_ + phi_bar_0_1_1_12_2_ + phi_bar_0_1_1_12_3_ + omega_0_1_1_12_) + (-5)*beta_0_1_1_12_ =l= 0 ;
c17_19_63__hi.. beta_0_1_1_13_ - (5 - (phi_bar_0_1_1_13_0_ + phi_bar_0_1_1_13_1_ + phi_bar_0_1_1_13_2_ + phi_bar_0_1_1_13_3_ + omega_0_1_1_13_)) =l= 0 ;
c17_19_64__hi.. 5 - (phi_bar_0_1_1_13_0_ + phi_bar_0_1_1_13_1_ + phi_bar_0_1_1_13_2_ + phi_bar_0_1_1_13_3_ + omega_0_1_1_13_) + (-5)*beta_0_1_1_13_ =l= 0 ;
c17_19_65__hi.. beta_0_1_1_14_ - (5 - (phi_bar_0_1_1_14_0_ + phi_bar_0_1_1_14_1_ + phi_bar_0_1_1_14_2_ + phi_bar_0_1_1_14_3_ + omega_0_1_1_14_)) =l= 0 ;
c17_19_66__hi.. 5 - (phi_bar_0_1_1_14_0_ + phi_bar_0_1_1_14_1_ + phi_bar_0_1_1_14_2_ + phi_bar_0_1_1_14_3_ + omega_0_1_1_14_) + (-5)*beta_0_1_1_14_ =l= 0 ;
c17_19_67__hi.. beta_0_1_1_17_ - (5 - (phi_bar_0_1_1_17_0_ + phi_bar_0_1_1_17_1_ + phi_bar_0_1_1_17_2_ + phi_bar_0_1_1_17_3_ + omega_0_1_1_17_)) =l= 0 ;
c17_19_68__hi.. 5 - (phi_bar_0_1_1_17_0_ + phi_bar_0_1_1_17_1_ + phi_bar_0_1_1_17_2_ + phi_bar_0_1_1_17_3_ + omega_0_1_1_17_) + (-5)*beta_0_1_1_17_ =l= 0 ;
c17_19_69__hi.. beta_0_1_1_18_ - (5 - (phi_bar_0_1_1_18_0_ + phi_bar_0_1_1_18_1_ + phi_bar_0_1_1_18_2_ + phi_bar_0_1_1_18_3_ + omega_0_1_1_18_)) =l= 0 ;
c17_19_70__hi.. 5 - (phi_bar_0_1_1_18_0_ + phi_bar_0_1_1_18_1_ + phi_bar_0_1_1_18_2_ + phi_bar_0_1_1_18_3_ + omega_0_1_1_18_) + (-5)*beta_0_1_1_18_ =l= 0 ;
c17_19_71__hi.. beta_0_1_1_19_ - (5 - (phi_bar_0_1_1_19_0_ + phi_bar_0_1_1_19_1_ + phi_bar_0_1_1_19_2_ + phi_bar_0_1_1_19_3_ + omega_0_1_1_19_)) =l= 0 ;
c17_19_72__hi.. 5 - (phi_bar_0_1_1_19_0_ + phi_bar_0_1_1_19_1_ + phi_bar_0_1_1_19_2_ + phi_bar_0_1_1_19_3_ + omega_0_1_1_19_) + (-5)*beta_0_1_1_19_ =l= 0 ;
c17_19_73__hi.. beta_0_1_1_22_ - (5 - (phi_bar_0_1_1_22_0_ + phi_bar_0_1_1_22_1_ + phi_bar_0_1_1_22_2_ + phi_bar_0_1_1_22_3_ + omega_0_1_1_22_)) =l= 0 ;
c17_19_74__hi.. 5 - (phi_bar_0_1_1_22_0_ + phi_bar_0_1_1_22_1_ + phi_bar_0_1_1_22_2_ + phi_bar_0_1_1_22_3_ + omega_0_1_1_22_) + (-5)*beta_0_1_1_22_ =l= 0 ;
c17_19_75__hi.. beta_0_1_1_23_ - (5 - (phi_bar_0_1_1_23_0_ + phi_bar_0_1_1_23_1_ + phi_bar_0_1_1_23_2_ + phi_bar_0_1_1_23_3_ + omega_0_1_1_23_)) =l= 0 ;
c17_19_76__hi.. 5 - (phi_bar_0_1_1_23_0_ + phi_bar_0_1_1_23_1_ + phi_bar_0_1_1_23_2_ + phi_bar_0_1_1_23_3_ + omega_0_1_1_23_) + (-5)*beta_0_1_1_23_ =l= 0 ;
c17_19_77__hi.. beta_0_1_1_24_ - (5 - (phi_bar_0_1_1_24_0_ + phi_bar_0_1_1_24_1_ + phi_bar_0_1_1_24_2_ + phi_bar_0_1_1_24_3_ + omega_0_1_1_24_)) =l= 0 ;
c17_19_78__hi.. 5 - (phi_bar_0_1_1_24_0_ + phi_bar_0_1_1_24_1_ + phi_bar_0_1_1_24_2_ + phi_bar_0_1_1_24_3_ + omega_0_1_1_24_) + (-5)*beta_0_1_1_24_ =l= 0 ;
c17_19_79__hi.. beta_0_1_1_27_ - (5 - (phi_bar_0_1_1_27_0_ + phi_bar_0_1_1_27_1_ + phi_bar_0_1_1_27_2_ + phi_bar_0_1_1_27_3_ + omega_0_1_1_27_)) =l= 0 ;
c17_19_80__hi.. 5 - (phi_bar_0_1_1_27_0_ + phi_bar_0_1_1_27_1_ + phi_bar_0_1_1_27_2_ + phi_bar_0_1_1_27_3_ + omega_0_1_1_27_) + (-5)*beta_0_1_1_27_ =l= 0 ;
c17_19_81__hi.. beta_0_1_1_28_ - (5 - (phi_bar_0_1_1_28_0_ + phi_bar_0_1_1_28_1_ + phi_bar_0_1_1_28_2_ + phi_bar_0_1_1_28_3_ + omega_0_1_1_28_)) =l= 0 ;
c17_19_82__hi.. 5 - (phi_bar_0_1_1_28_0_ + phi_bar_0_1_1_28_1_ + phi_bar_0_1_1_28_2_ + phi_bar_0_1_1_28_3_ + omega_0_1_1_28_) + (-5)*beta_0_1_1_28_ =l= 0 ;
c17_19_83__hi.. beta_0_1_1_29_ - (5 - (phi_bar_0_1_1_29_0_ + phi_bar_0_1_1_29_1_ + phi_bar_0_1_1_29_2_ + phi_bar_0_1_1_29_3_ + omega_0_1_1_29_)) =l= 0 ;
c17_19_84__hi.. 5 - (phi_bar_0_1_1_29_0_ + phi_bar_0_1_1_29_1_ + phi_bar_0_1_1_29_2_ + phi_bar_0_1_1_29_3_ + omega_0_1_1_29_) + (-5)*beta_0_1_1_29_ =l= 0 ;
c17_19_85__hi.. beta_0_1_1_32_ - (5 - (phi_bar_0_1_1_32_0_ + phi_bar_0_1_1_32_1_ + phi_bar_0_1_1_32_2_ + phi_bar_0_1_1_32_3_ + omega_0_1_1_32_)) =l= 0 ;
c17_19_86__hi.. 5 - (phi_bar_0_1_1_32_0_ + phi_bar_0_1_1_32_1_ + phi_bar_0_1_1_32_2_ + phi_bar_0_1_1_32_3_ + omega_0_1_1_32_) + (-5)*beta_0_1_1_32_ =l= 0 ;
c17_19_87__hi.. beta_0_1_1_33_ - (5 - (phi_bar_0_1_1_33_0_ + phi_bar_0_1_1_33_1_ + phi_bar_0_1_1_33_2_ + phi_bar_0_1_1_33_3_ + omega_0_1_1_33_)) =l= 0 ;
c17_19_88__hi.. 5 - (phi_bar_0_1_1_33_0_ + phi_bar_0_1_1_33_1_ + phi_bar_0_1_1_33_2_ + phi_bar_0_1_1_33_3_ + omega_0_1_1_33_) + (-5)*beta_0_1_1_33_ =l= 0 ;
c17_19_89__hi.. beta_0_1_1_34_ - (5 - (phi_bar_0_1_1_34_0_ + phi_bar_0_1_1_34_1_ + phi_bar_0_1_1_34_2_ + phi_bar_0_1_1_34_3_ + omega_0_1_1_34_)) =l= 0 ;
c17_19_90__hi.. 5 - (phi_bar_0_1_1_34_0_ + phi_bar_0_1_1_34_1_ + phi_bar_0_1_1_34_2_ + phi_bar_0_1_1_34_3_ + omega_0_1_1_34_) + (-5)*beta_0_1_1_34_ =l= 0 ;
c17_19_91__hi.. beta_0_1_1_37_ - (5 - (phi_bar_0_1_1_37_0_ + phi_bar_0_1_1_37_1_ + phi_bar_0_1_1_37_2_ + phi_bar_0_1_1_37_3_ + omega_0_1_1_37_)) =l= 0 ;
c17_19_92__hi.. 5 - (phi_bar_0_1_1_37_0_ + phi_bar_0_1_1_37_1_ + phi_bar_0_1_1_37_2_ + phi_bar_0_1_1_37_3_ + omega_0_1_1_37_) + (-5)*beta_0_1_1_37_ =l= 0 ;
c17_19_93__hi.. beta_0_1_1_38_ - (5 - (phi_bar_0_1_1_38_0_ + phi_bar_0_1_1_38_1_ + phi_bar_0_1_1_38_2_ + phi_bar_0_1_1_38_3_ + omega_0_1_1_38_)) =l= 0 ;
c17_19_94__hi.. 5 - (phi_bar_0_1_1_38_0_ + phi_bar_0_1_1_38_1_ + phi_bar_0_1_1_38_2_ + phi_bar_0_1_1_38_3_ + omega_0_1_1_38_) + (-5)*beta_0_1_1_38_ =l= 0 ;
c17_19_95__hi.. beta_0_1_1_39_ - (5 - (phi_bar_0_1_1_39_0_ + phi_bar_0_1_1_39_1_ + phi_bar_0_1_1_39_2_ + phi_bar_0_1_1_39_3_ + omega_0_1_1_39_)) =l= 0 ;
c17_19_96__hi.. 5 - (phi_bar_0_1_1_39_0_ + phi_bar_0_1_1_39_1_ + phi_bar_0_1_1_39_2_ + phi_bar_0_1_1_39_3_ + omega_0_1_1_39_) + (-5)*beta_0_1_1_39_ =l= 0 ;
c17_19_97__hi.. beta_0_1_2_2_ - (5 - (phi_bar_0_1_2_2_0_ + phi_bar_0_1_2_2_1_ + phi_bar_0_1_2_2_2_ + phi_bar_0_1_2_2_3_ + omega_0_1_2_2_)) =l= 0 ;
c17_19_98__hi.. 5 - (phi_bar_0_1_2_2_0_ + phi_bar_0_1_2_2_1_ + phi_bar_0_1_2_2_2_ + phi_bar_0_1_2_2_3_ + omega_0_1_2_2_) + (-5)*beta_0_1_2_2_ =l= 0 ;
c17_19_99__hi.. beta_0_1_2_3_ - (5 - (phi_bar_0_1_2_3_0_ + phi_bar_0_1_2_3_1_ + phi_bar_0_1_2_3_2_ + phi_bar_0_1_2_3_3_ + omega_0_1_2_3_)) =l= 0 ;
c17_19_100__hi.. 5 - (phi_bar_0_1_2_3_0_ + phi_bar_0_1_2_3_1_ + phi_bar_0_1_2_3_2_ + phi_bar_0_1_2_3_3_ + omega_0_1_2_3_) + (-5)*beta_0_1_2_3_ =l= 0 ;
c17_19_101__hi.. beta_0_1_2_4_ - (5 - (phi_bar_0_1_2_4_0_ + phi_bar_0_1_2_4_1_ + phi_bar_0_1_2_4_2_ + phi_bar_0_1_2_4_3_ + omega_0_1_2_4_)) =l= 0 ;
c17_19_102__hi.. 5 - (phi_bar_0_1_2_4_0_ + phi_bar_0_1_2_4_1_ + phi_bar_0_1_2_4_2_ + phi_bar_0_1_2_4_3_ + omega_0_1_2_4_) + (-5)*beta_0_1_2_4_ =l= 0 ;
c17_19_103__hi.. beta_0_1_2_7_ - (5 - (phi_bar_0_1_2_7_0_ + phi_bar_0_1_2_7_1_ + phi_bar_0_1_2_7_2_ + phi_bar_0_1_2_7_3_ + omega_0_1_2_7_)) =l= 0 ;
c17_19_104__hi.. 5 - (phi_bar_0_1_2_7_0_ + phi_bar_0_1_2_7_1_ + phi_bar_0_1_2_7_2_ + phi_bar_0_1_2_7_3_ + omega_0_1_2_7_) + (-5)*beta_0_1_2_7_ =l= 0 ;
c17_19_105__hi.. beta_0_1_2_8_ - (5 - (phi_bar_0_1_2_8_0_ + phi_bar_0_1_2_8_1_ + phi_bar_0_1_2_8_2_ + phi_bar_0_1_2_8_3_ + omega_0_1_2_8_)) =l= 0 ;
c17_19_106__hi.. 5 - (phi_bar_0_1_2_8_0_ + phi_bar_0_1_2_8_1_ + phi_bar_0_1_2_8_2_ + phi_bar_0_1_2_8_3_ + omega_0_1_2_8_) + (-5)*beta_0_1_2_8_ =l= 0 ;
c17_19_107__hi.. beta_0_1_2_9_ - (5 - (phi_bar_0_1_2_9_0_ + phi_bar_0_1_2_9_1_ + phi_bar_0_1_2_9_2_ + phi_bar_0_1_2_9_3_ + omega_0_1_2_9_)) =l= 0 ;
c17_19_108__hi.. 5 - (phi_bar_0_1_2_9_0_ + phi_bar_0_1_2_9_1_ + phi_bar_0_1_2_9_2_ + phi_bar_0_1_2_9_3_ + omega_0_1_2_9_) + (-5)*beta_0_1_2_9_ =l= 0 ;
c17_19_109__hi.. beta_0_1_2_12_ - (5 - (phi_bar_0_1_2_12_0_ + phi_bar_0_1_2_12_1_ + phi_bar_0_1_2_12_2_ + phi_bar_0_1_2_12_3_ + omega_0_1_2_12_)) =l= 0 ;
c17_19_110__hi.. 5 - (phi_bar_0_1_2_12_0_ + phi_bar_0_1_2_12_1_ + phi_bar_0_1_2_12_2_ + phi_bar_0_1_2_12_3_ + omega_0_1_2_12_) + (-5)*beta_0_1_2_12_ =l= 0 ;
c17_19_111__hi.. beta_0_1_2_13_ - (5 - (phi_bar_0_1_2_13_0_ + phi_bar_0_1_2_13_1_ + phi_bar_0_1_2_13_2_ + phi_bar_0_1_2_13_3_ + omega_0_1_2_13_)) =l= 0 ;
c17_19_112__hi.. 5 - (phi_bar_0_1_2_13_0_ + phi_bar_0_1_2_13_1_ + phi_bar_0_1_2_13_2_ + phi_bar_0_1_2_13_3_ + omega_0_1_2_13_) + (-5)*beta_0_1_2_13_ =l= 0 ;
c17_19_113__hi.. beta_0_1_2_14_ - (5 - (phi_bar_0_1_2_14_0_ + phi_bar_0_1_2_14_1_ + phi_bar_0_1_2_14_2_ + phi_bar_0_1_2_14_3_ + omega_0_1_2_14_)) =l= 0 ;
c17_19_114__hi.. 5 - (phi_bar_0_1_2_14_0_ + phi_bar_0_1_2_14_1_ + phi_bar_0_1_2_14_2_ + phi_bar_0_1_2_14_3_ + omega_0_1_2_14_) + (-5)*beta_0_1_2_14_ =l= 0 ;
c17_19_115__hi.. beta_0_1_2_17_ - (5 - (phi_bar_0_1_2_17_0_ + phi_bar_0_1_2_17_1_ + phi_bar_0_1_2_17_2_ + phi_bar_0_1_2_17_3_ + omega_0_1_2_17_)) =l= 0 ;
c17_19_116__hi.. 5 - (phi_bar_0_1_2_17_0_ + phi_bar_0_1_2_17_1_ + phi_bar_0_1_2_17_2_ + phi_bar_0_1_2_17_3_ + omega_0_1_2_17_) + (-5)*beta_0_1_2_17_ =l= 0 ;
c17_19_117__hi.. beta_0_1_2_18_ - (5 - (phi_bar_0_1_2_18_0_ + phi_bar_0_1_2_18_1_ + phi_bar_0_1_2_18_2_ + phi_bar_0_1_2_18_3_ + omega_0_1_2_18_)) =l= 0 ;
c17_19_118__hi.. 5 - (phi_bar_0_1_2_18_0_ + phi_bar_0_1_2_18_1_ + phi_bar_0_1_2_18_2_ + phi_bar_0_1_2_18_3_ + omega_0_1_2_18_) + (-5)*beta_0_1_2_18_ =l= 0 ;
c17_19_119__hi.. beta_0_1_2_19_ - (5 - (phi_bar_0_1_2_19_0_ + phi_bar_0_1_2_19_1_ + phi_bar_0_1_2_19_2_ + phi_bar_0_1_2_19_3_ + omega_0_1_2_19_)) =l= 0 ;
c17_19_120__hi.. 5 - (phi_bar_0_1_2_19_0_ + phi_bar_0_1_2_19_1_ + phi_bar_0_1_2_19_2_ + phi_bar_0_1_2_19_3_ + omega_0_1_2_19_) + (-5)*beta_0_1_2_19_ =l= 0 ;
c17_19_121__hi.. beta_0_1_2_22_ - (5 - (phi_bar_0_1_2_22_0_ + phi_bar_0_1_2_22_1_ + phi_bar_0_1_2_22_2_ + phi_bar_0_1_2_22_3_ + omega_0_1_2_22_)) =l= 0 ;
c17_19_122__hi.. 5 - (phi_bar_0_1_2_22_0_ + phi_bar_0_1_2_22_1_ + phi_bar_0_1_2_22_2_ + phi_bar_0_1_2_22_3_ + omega_0_1_2_22_) + (-5)*beta_0_1_2_22_ =l= 0 ;
c17_19_123__hi.. beta_0_1_2_23_ - (5 - (phi_bar_0_1_2_23_0_ + phi_bar_0_1_2_23_1_ + phi_bar_0_1_2_23_2_ + phi_bar_0_1_2_23_3_ + omega_0_1_2_23_)) =l= 0 ;
c17_19_124__hi.. 5 - (phi_bar_0_1_2_23_0_ + phi_bar_0_1_2_23_1_ + phi_bar_0_1_2_23_2_ + phi_bar_0_1_2_23_3_ + omega_0_1_2_23_) + (-5)*beta_0_1_2_23_ =l= 0 ;
c17_19_125__hi.. beta_0_1_2_24_ - (5 - (phi_bar_0_1_2_24_0_ + phi_bar_0_1_2_24_1_ + phi_bar_0_1_2_24_2_ + phi_bar_0_1_2_24_3_ + omega_0_1_2_24_)) =l= 0 ;
c17_19_126__hi.. 5 - (phi_bar_0_1_2_24_0_ + phi_bar_0_1_2_24_1_ + phi_bar_0_1_2_24_2_ + phi_bar_0_1_2_24_3_ + omega_0_1_2_24_) + (-5)*beta_0_1_2_24_ =l= 0 ;
c17_19_127__hi.. beta_0_1_2_27_ - (5 - (phi_bar_0_1_2_27_0_ + phi_bar_0_1_2_27_1_ + phi_bar_0_1_2_27_2_ + phi_bar_0_1_2_27_3_ + omega_0_1_2_27_)) =l= 0 ;
c17_19_128__hi.. 5 - (phi_bar_0_1_2_27_0_ + phi_bar_0_1_2_27_1_ + phi_bar_0_1_2_27_2_ + phi_bar_0_1_2_27_3_ + omega_0_1_2_27_) + (-5)*beta_0_1_2_27_ =l= 0 ;
c17_19_129__hi.. beta_0_1_2_28_ - (5 - (phi_bar_0_1_2_28_0_ + phi_bar_0_1_2_28_1_ + phi_bar_0_1_2_28_2_ + phi_bar_0_1_2_28_3_ + omega_0_1_2_28_)) =l= 0 ;
c17_19_130__hi.. 5 - (phi_bar_0_1_2_28_0_ + phi_bar_0_1_2_28_1_ + phi_bar_0_1_2_28_2_ + phi_bar_0_1_2_28_3_ + omega_0_1_2_28_) + (-5)*beta_0_1_2_28_ =l= 0 ;
c17_19_131__hi.. beta_0_1_2_29_ - (5 - (phi_bar_0_1_2_29_0_ + phi_bar_0_1_2_29_1_ + phi_bar_0_1_2_29_2_ + phi_bar_0_1_2_29_3_ + omega_0_1_2_29_)) =l= 0 ;
c17_19_132__hi.. 5 - (phi_bar_0_1_2_29_0_ + phi_bar_0_1_2_29_1_ + phi_bar_0_1_2_29_2_ + phi_bar_0_1_2_29_3_ + omega_0_1_2_29_) + (-5)*beta_0_1_2_29_ =l= 0 ;
c17_19_133__hi.. beta_0_1_2_32_ - (5 - (phi_bar_0_1_2_32_0_ + phi_bar_0_1_2_32_1_ + phi_bar_0_1_2_32_2_ + phi_bar_0_1_2_32_3_ + omega_0_1_2_32_)) =l= 0 ;
c17_19_134__hi.. 5 - (phi_bar_0_1_2_32_0_ + phi_bar_0_1_2_32_1_ + phi_bar_0_1_2_32_2_ + phi_bar_0_1_2_32_3_ + omega_0_1_2_32_) + (-5)*beta_0_1_2_32_ =l= 0 ;
c17_19_135__hi.. beta_0_1_2_33_ - (5 - (phi_bar_0_1_2_33_0_ + phi_bar_0_1_2_33_1_ + phi_bar_0_1_2_33_2_ + phi_bar_0_1_2_33_3_ + omega_0_1_2_33_)) =l= 0 ;
c17_19_136__hi.. 5 - (phi_bar_0_1_2_33_0_ + phi_bar_0_1_2_33_1_ + phi_bar_0_1_2_33_2_ + phi_bar_0_1_2_33_3_ + omega_0_1_2_33_) + (-5)*beta_0_1_2_33_ =l= 0 ;
c17_19_137__hi.. beta_0_1_2_34_ - (5 - (phi_bar_0_1_2_34_0_ + phi_bar_0_1_2_34_1_ + phi_bar_0_1_2_34_2_ + phi_bar_0_1_2_34_3_ + omega_0_1_2_34_)) =l= 0 ;
c17_19_138__hi.. 5 - (phi_bar_0_1_2_34_0_ + phi_bar_0_1_2_34_1_ + phi_bar_0_1_2_34_2_ + phi_bar_0_1_2_34_3_ + omega_0_1_2_34_) + (-5)*beta_0_1_2_34_ =l= 0 ;
c17_19_139__hi.. beta_0_1_2_37_ - (5 - (phi_bar_0_1_2_37_0_ + phi_bar_0_1_2_37_1_ + phi_bar_0_1_2_37_2_ + phi_bar_0_1_2_37_3_ + omega_0_1_2_37_)) =l= 0 ;
c17_19_140__hi.. 5 - (phi_bar_0_1_2_37_0_ + phi_bar_0_1_2_37_1_ + phi_bar_0_1_2_37_2_ + phi_bar_0_1_2_37_3_ + omega_0_1_2_37_) + (-5)*beta_0_1_2_37_ =l= 0 ;
c17_19_141__hi.. beta_0_1_2_38_ - (5 - (phi_bar_0_1_2_38_0_ + phi_bar_0_1_2_38_1_ + phi_bar_0_1_2_38_2_ + phi_bar_0_1_2_38_3_ + omega_0_1_2_38_)) =l= 0 ;
c17_19_142__hi.. 5 - (phi_bar_0_1_2_38_0_ + phi_bar_0_1_2_38_1_ + phi_bar_0_1_2_38_2_ + phi_bar_0_1_2_38_3_ + omega_0_1_2_38_) + (-5)*beta_0_1_2_38_ =l= 0 ;
c17_19_143__hi.. beta_0_1_2_39_ - (5 - (phi_bar_0_1_2_39_0_ + phi_bar_0_1_2_39_1_ + phi_bar_0_1_2_39_2_ + phi_bar_0_1_2_39_3_ + omega_0_1_2_39_)) =l= 0 ;
c17_19_144__hi.. 5 - (phi_bar_0_1_2_39_0_ + phi_bar_0_1_2_39_1_ + phi_bar_0_1_2_39_2_ + phi_bar_0_1_2_39_3_ + omega_0_1_2_39_) + (-5)*beta_0_1_2_39_ =l= 0 ;
c21_22_1__hi.. psi_bar_0_1_0_0_ + (-1) =l= 0 ;
c21_22_2__hi.. psi_bar_0_1_0_0_ + (-1) =l= 0 ;
c21_22_3__hi.. psi_bar_0_1_0_0_ - beta_0_1_0_2_ =l= 0 ;
c21_22_4__hi.. psi_bar_0_1_0_0_ - beta_0_1_0_3_ =l= 0 ;
c21_22_5__hi.. psi_bar_0_1_0_0_ - beta_0_1_0_4_ =l= 0 ;
c21_22_6__hi.. 1 - psi_bar_0_1_0_0_ - (5 - (1 + 1 + beta_0_1_0_2_ + beta_0_1_0_3_ + beta_0_1_0_4_)) =l= 0 ;
c21_22_7__hi.. psi_bar_0_1_0_1_ + (-1) =l= 0 ;
c21_22_8__hi.. psi_bar_0_1_0_1_ - beta_0_1_0_6_ =l= 0 ;
c21_22_9__hi.. psi_bar_0_1_0_1_ - beta_0_1_0_7_ =l= 0 ;
c21_22_10__hi.. psi_bar_0_1_0_1_ + (-1) =l= 0 ;
c21_22_11__hi.. psi_bar_0_1_0_1_ - beta_0_1_0_9_ =l= 0 ;
c21_22_12__hi.. 1 - psi_bar_0_1_0_1_ - (5 - (1 + beta_0_1_0_6_ + beta_0_1_0_7_ + 1 + beta_0_1_0_9_)) =l= 0 ;
c21_22_13__hi.. psi_bar_0_1_0_2_ + (-1) =l= 0 ;
c21_22_14__hi.. psi_bar_0_1_0_2_ - beta_0_1_0_11_ =l= 0 ;
c21_22_15__hi.. psi_bar_0_1_0_2_ - beta_0_1_0_12_ =l= 0 ;
c21_22_16__hi.. psi_bar_0_1_0_2_ + (-1) =l= 0 ;
c21_22_17__hi.. psi_bar_0_1_0_2_ - beta_0_1_0_14_ =l= 0 ;
c21_22_18__hi.. 1 - psi_bar_0_1_0_2_ - (5 - (1 + beta_0_1_0_11_ + beta_0_1_0_12_ + 1 + beta_0_1_0_14_)) =l= 0 ;
c21_22_19__hi.. psi_bar_0_1_0_3_ + (-1) =l= 0 ;
c21_22_20__hi.. psi_bar_0_1_0_3_ - beta_0_1_0_16_ =l= 0 ;
c21_22_21__hi.. psi_bar_0_1_0_3_ - beta_0_1_0_17_ =l= 0 ;
c21_22_22__hi.. psi_bar_0_1_0_3_ + (-1) =l= 0 ;
c21_22_23__hi.. psi_bar_0_1_0_3_ - beta_0_1_0_19_ =l= 0 ;
c21_22_24__hi.. 1 - psi_bar_0_1_0_3_ - (5 - (1 + beta_0_1_0_16_ + beta_0_1_0_17_ + 1 + beta_0_1_0_19_)) =l= 0 ;
c21_22_25__hi.. psi_bar_0_1_0_4_ + (-1) =l= 0 ;
c21_22_26__hi.. psi_bar_0_1_0_4_ + (-1) =l= 0 ;
c21_22_27__hi.. psi_bar_0_1_0_4_ - beta_0_1_0_22_ =l= 0 ;
c21_22_28__hi.. psi_bar_0_1_0_4_ - beta_0_1_0_23_ =l= 0 ;
c21_22_29__hi.. psi_bar_0_1_0_4_ - beta_0_1_0_24_ =l= 0 ;
c21_22_30__hi.. 1 - psi_bar_0_1_0_4_ - (5 - (1 + 1 + beta_0_1_0_22_ + beta_0_1_0_23_ + beta_0_1_0_24_)) =l= 0 ;
c21_22_31__hi.. psi_bar_0_1_0_5_ + (-1) =l= 0 ;
c21_22_32__hi.. psi_bar_0_1_0_5_ - beta_0_1_0_26_ =l= 0 ;
c21_22_33__hi.. psi_bar_0_1_0_5_ - beta_0_1_0_27_ =l= 0 ;
c21_22_34__hi.. psi_bar_0_1_0_5_ + (-1) =l= 0 ;
c21_22_35__hi.. psi_bar_0_1_0_5_ - beta_0_1_0_29_ =l= 0 ;
c21_22_36__hi.. 1 - psi_bar_0_1_0_5_ - (5 - (1 + beta_0_1_0_26_ + beta_0_1_0_27_ + 1 + beta_0_1_0_29_)) =l= 0 ;
c21_22_37__hi.. psi_bar_0_1_0_6_ + (-1) =l= 0 ;
c21_22_38__hi.. psi_bar_0_1_0_6_ - beta_0_1_0_31_ =l= 0 ;
c21_22_39__hi.. psi_bar_0_1_0_6_ - beta_0_1_0_32_ =l= 0 ;
c21_22_40__hi.. psi_bar_0_1_0_6_ + (-1) =l= 0 ;
c21_22_41__hi.. psi_bar_0_1_0_6_ - beta_0_1_0_34_ =l= 0 ;
c21_22_42__hi.. 1 - psi_bar_0_1_0_6_ - (5 - (1 + beta_0_1_0_31_ + beta_0_1_0_32_ + 1 + beta_0_1_0_34_)) =l= 0 ;
c21_22_43__hi.. psi_bar_0_1_0_7_ + (-1) =l= 0 ;
c21_22_44__hi.. psi_bar_0_1_0_7_ - beta_0_1_0_36_ =l= 0 ;
c21_22_45__hi.. psi_bar_0_1_0_7_ - beta_0_1_0_37_ =l= 0 ;
c21_22_46__hi.. psi_bar_0_1_0_7_ + (-1) =l= 0 ;
c21_22_47__hi.. psi_bar_0_1_0_7_ - beta_0_1_0_39_ =l= 0 ;
c21_22_48__hi.. 1 - psi_bar_0_1_0_7_ - (5 - (1 + beta_0_1_0_36_ + beta_0_1_0_37_ + 1 + beta_0_1_0_39_)) =l= 0 ;
c21_22_49__hi.. psi_bar_0_1_1_0_ + (-1) =l= 0 ;
c21_22_50__hi.. psi_bar_0_1_1_0_ + (-1) =l= 0 ;
c21_22_51__hi.. psi_bar_0_1_1_0_ - beta_0_1_1_2_ =l= 0 ;
c21_22_52__hi.. psi_bar_0_1_1_0_ - beta_0_1_1_3_ =l= 0 ;
c21_22_53__hi.. psi_bar_0_1_1_0_ - beta_0_1_1_4_ =l= 0 ;
c21_22_54__hi.. 1 - psi_bar_0_1_1_0_ - (5 - (1 + 1 + beta_0_1_1_2_ + beta_0_1_1_3_ + beta_0_1_1_4_)) =l= 0 ;
c21_22_55__hi.. psi_bar_0_1_1_1_ + (-1) =l= 0 ;
c21_22_56__hi.. psi_bar_0_1_1_1_ + (-1) =l= 0 ;
c21_22_57__hi.. psi_bar_0_1_1_1_ - beta_0_1_1_7_ =l= 0 ;
c21_22_58__hi.. psi_bar_0_1_1_1_ - beta_0_1_1_8_ =l= 0 ;
c21_22_59__hi.. psi_bar_0_1_1_1_ - beta_0_1_1_9_ =l= 0 ;
c21_22_60__hi.. 1 - psi_bar_0_1_1_1_ - (5 - (1 + 1 + beta_0_1_1_7_ + beta_0_1_1_8_ + beta_0_1_1_9_)) =l= 0 ;
c21_22_61__hi.. psi_bar_0_1_1_2_ + (-1) =l= 0 ;
c21_22_62__hi.. psi_bar_0_1_1_2_ + (-1) =l= 0 ;
c21_22_63__hi.. psi_bar_0_1_1_2_ - beta_0_1_1_12_ =l= 0 ;
c21_22_64__hi.. psi_bar_0_1_1_2_ - beta_0_1_1_13_ =l= 0 ;
c21_22_65__hi.. psi_bar_0_1_1_2_ - beta_0_1_1_14_ =l= 0 ;
c21_22_66__hi.. 1 - psi_bar_0_1_1_2_ - (5 - (1 + 1 + beta_0_1_1_12_ + beta_0_1_1_13_ + beta_0_1_1_14_)) =l= 0 ;
c21_22_67__hi.. psi_bar_0_1_1_3_ + (-1) =l= 0 ;
c21_22_68__hi.. psi_bar_0_1_1_3_ + (-1) =l= 0 ;
c21_22_69__hi.. psi_bar_0_1_1_3_ - beta_0_1_1_17_ =l= 0 ;
c21_22_70__hi.. psi_bar_0_1_1_3_ - beta_0_1_1_18_ =l= 0 ;
c21_22_71__hi.. psi_bar_0_1_1_3_ - beta_0_1_1_19_ =l= 0 ;
c21_22_72__hi.. 1 - psi_bar_0_1_1_3_ - (5 - (1 + 1 + beta_0_1_1_17_ + beta_0_1_1_18_ + beta_0_1_1_19_)) =l= 0 ;
c21_22_73__hi.. psi_bar_0_1_1_4_ + (-1) =l= 0 ;
c21_22_74__hi.. psi_bar_0_1_1_4_ + (-1) =l= 0 ;
c21_22_75__hi.. psi_bar_0_1_1_4_ - beta_0_1_1_22_ =l= 0 ;
c21_22_76__hi.. psi_bar_0_1_1_4_ - beta_0_1_1_23_ =l= 0 ;
c21_22_77__hi.. psi_bar_0_1_1_4_ - beta_0_1_1_24_ =l= 0 ;
c21_22_78__hi.. 1 - psi_bar_0_1_1_4_ - (5 - (1 + 1 + beta_0_1_1_22_ + beta_0_1_1_23_ + beta_0_1_1_24_)) =l= 0 ;
c21_22_79__hi.. psi_bar_0_1_1_5_ + (-1) =l= 0 ;
c21_22_80__hi.. psi_bar_0_1_1_5_ + (-1) =l= 0 ;
c21_22_81__hi.. psi_bar_0_1_1_5_ - beta_0_1_1_27_ =l= 0 ;
c21_22_82__hi.. psi_bar_0_1_1_5_ - beta_0_1_1_28_ =l= 0 ;
c21_22_83__hi.. psi_bar_0_1_1_5_ - beta_0_1_1_29_ =l= 0 ;
c21_22_84__hi.. 1 - psi_bar_0_1_1_5_ - (5 - (1 + 1 + beta_0_1_1_27_ + beta_0_1_1_28_ + beta_0_1_1_29_)) =l= 0 ;
c21_22_85__hi.. psi_bar_0_1_1_6_ + (-1) =l= 0 ;
c21_22_86__hi.. psi_bar_0_1_1_6_ + (-1) =l= 0 ;
c21_22_87__hi.. psi_bar_0_1_1_6_ - beta_0_1_1_32_ =l= 0 ;
c21_22_88__hi.. psi_bar_0_1_1_6_ - beta_0_1_1_33_ =l= 0 ;
c21_22_89__hi.. psi_bar_0_1_1_6_ - beta_0_1_1_34_ =l= 0 ;
c21_22_90__hi.. 1 - psi_bar_0_1_1_6_ - (5 - (1 + 1 + beta_0_1_1_32_ + beta_0_1_1_33_ + beta_0_1_1_34_)) =l= 0 ;
c21_22_91__hi.. psi_bar_0_1_1_7_ + (-1) =l= 0 ;
c21_22_92__hi.. psi_bar_0_1_1_7_ + (-1) =l= 0 ;
c21_22_93__hi.. psi_bar_0_1_1_7_ - beta_0_1_1_37_ =l= 0 ;
c21_22_94__hi.. psi_bar_0_1_1_7_ - beta_0_1_1_38_ =l= 0 ;
c21_22_95__hi.. psi_bar_0_1_1_7_ - beta_0_1_1_39_ =l= 0 ;
c21_22_96__hi.. 1 - psi_bar_0_1_1_7_ - (5 - (1 + 1 + beta_0_1_1_37_ + beta_0_1_1_38_ + beta_0_1_1_39_)) =l= 0 ;
c21_22_97__hi.. psi_bar_0_1_2_0_ + (-1) =l= 0 ;
c21_22_98__hi.. psi_bar_0_1_2_0_ + (-1) =l= 0 ;
c21_22_99__hi.. psi_bar_0_1_2_0_ - beta_0_1_2_2_ =l= 0 ;
c21_22_100__hi.. psi_bar_0_1_2_0_ - beta_0_1_2_3_ =l= 0 ;
c21_22_101__hi.. psi_bar_0_1_2_0_ - beta_0_1_2_4_ =l= 0 ;
c21_22_102__hi.. 1 - psi_bar_0_1_2_0_ - (5 - (1 + 1 + beta_0_1_2_2_ + beta_0_1_2_3_ + beta_0_1_2_4_)) =l= 0 ;
c21_22_103__hi.. psi_bar_0_1_2_1_ + (-1) =l= 0 ;
c21_22_104__hi.. psi_bar_0_1_2_1_ + (-1) =l= 0 ;
c21_22_105__hi.. psi_bar_0_1_2_1_ - beta_0_1_2_7_ =l= 0 ;
c21_22_106__hi.. psi_bar_0_1_2_1_ - beta_0_1_2_8_ =l= 0 ;
c21_22_107__hi.. psi_bar_0_1_2_1_ - beta_0_1_2_9_ =l= 0 ;
c21_22_108__hi.. 1 - psi_bar_0_1_2_1_ - (5 - (1 + 1 + beta_0_1_2_7_ + beta_0_1_2_8_ + beta_0_1_2_9_)) =l= 0 ;
c21_22_109__hi.. psi_bar_0_1_2_2_ + (-1) =l= 0 ;
c21_22_110__hi.. psi_bar_0_1_2_2_ + (-1) =l= 0 ;
c21_22_111__hi.. psi_bar_0_1_2_2_ - beta_0_1_2_12_ =l= 0 ;
c21_22_112__hi.. psi_bar_0_1_2_2_ - beta_0_1_2_13_ =l= 0 ;
c21_22_113__hi.. psi_bar_0_1_2_2_ - beta_0_1_2_14_ =l= 0 ;
c21_22_114__hi.. 1 - psi_bar_0_1_2_2_ - (5 - (1 + 1 + beta_0_1_2_12_ + beta_0_1_2_13_ + beta_0_1_2_14_)) =l= 0 ;
c21_22_115__hi.. psi_bar_0_1_2_3_ + (-1) =l= 0 ;
c21_22_116__hi.. psi_bar_0_1_2_3_ + (-1) =l= 0 ;
c21_22_117__hi.. psi_bar_0_1_2_3_ - beta_0_1_2_17_ =l= 0 ;
c21_22_118__hi.. psi_bar_0_1_2_3_ - beta_0_1_2_18_ =l= 0 ;
c21_22_119__hi.. psi_bar_0_1_2_3_ - beta_0_1_2_19_ =l= 0 ;
c21_22_120__hi.. 1 - psi_bar_0_1_2_3_ - (5 - (1 + 1 + beta_0_1_2_17_ + beta_0_1_2_18_ + beta_0_1_2_19_)) =l= 0 ;
c21_22_121__hi.. psi_bar_0_1_2_4_ + (-1) =l= 0 ;
c21_22_122__hi.. psi_bar_0_1_2_4_ + (-1) =l= 0 ;
c21_22_123__hi.. psi_bar_0_1_2_4_ - beta_0_1_2_22_ =l= 0 ;
c21_22_124__hi.. psi_bar_0_1_2_4_ - beta_0_1_2_23_ =l= 0 ;
c21_22_125__hi.. psi_bar_0_1_2_4_ - beta_0_1_2_24_ =l= 0 ;
c21_22_126__hi.. 1 - psi_bar_0_1_2_4_ - (5 - (1 + 1 + beta_0_1_2_22_ + beta_0_1_2_23_ + beta_0_1_2_24_)) =l= 0 ;
c21_22_127__hi.. psi_bar_0_1_2_5_ + (-1) =l= 0 ;
c21_22_128__hi.. psi_bar_0_1_2_5_ + (-1) =l= 0 ;
c21_22_129__hi.. psi_bar_0_1_2_5_ - beta_0_1_2_27_ =l= 0 ;
c21_22_130__hi.. psi_bar_0_1_2_5_ - beta_0_1_2_28_ =l= 0 ;
c21_22_131__hi.. psi_bar_0_1_2_5_ - beta_0_1_2_29_ =l= 0 ;
c21_22_132__hi.. 1 - psi_bar_0_1_2_5_ - (5 - (1 + 1 + beta_0_1_2_27_ + beta_0_1_2_28_ + beta_0_1_2_29_)) =l= 0 ;
c21_22_133__hi.. psi_bar_0_1_2_6_ + (-1) =l= 0 ;
c21_22_134__hi.. psi_bar_0_1_2_6_ + (-1) =l= 0 ;
c21_22_135__hi.. psi_bar_0_1_2_6_ - beta_0_1_2_32_ =l= 0 ;
c21_22_136__hi.. psi_bar_0_1_2_6_ - beta_0_1_2_33_ =l= 0 ;
c21_22_137__hi.. psi_bar_0_1_2_6_ - beta_0_1_2_34_ =l= 0 ;
c21_22_138__hi.. 1 - psi_bar_0_1_2_6_ - (5 - (1 + 1 + beta_0_1_2_32_ + beta_0_1_2_33_ + beta_0_1_2_34_)) =l= 0 ;
c21_22_139__hi.. psi_bar_0_1_2_7_ + (-1) =l= 0 ;
c21_22_140__hi.. psi_bar_0_1_2_7_ + (-1) =l= 0 ;
c21_22_141__hi.. psi_bar_0_1_2_7_ - beta_0_1_2_37_ =l= 0 ;
c21_22_142__hi.. psi_bar_0_1_2_7_ - beta_0_1_2_38_ =l= 0 ;
c21_22_143__hi.. psi_bar_0_1_2_7_ - beta_0_1_2_39_ =l= 0 ;
c21_22_144__hi.. 1 - psi_bar_0_1_2_7_ - (5 - (1 + 1 + beta_0_1_2_37_ + beta_0_1_2_38_ + beta_0_1_2_39_)) =l= 0 ;
c24_25_1__hi.. psi_0_1_0_ - psi_bar_0_1_0_0_ =l= 0 ;
c24_25_2__hi.. psi_0_1_0_ - psi_bar_0_1_0_1_ =l= 0 ;
c24_25_3__hi.. psi_0_1_0_ - psi_bar_0_1_0_2_ =l= 0 ;
c24_25_4__hi.. psi_0_1_0_ - psi_bar_0_1_0_3_ =l= 0 ;
c24_25_5__hi.. psi_0_1_0_ - psi_bar_0_1_0_4_ =l= 0 ;
c24_25_6__hi.. psi_0_1_0_ - psi_bar_0_1_0_5_ =l= 0 ;
c24_25_7__hi.. psi_0_1_0_ - psi_bar_0_1_0_6_ =l= 0 ;
c24_25_8__hi.. psi_0_1_0_ - psi_bar_0_1_0_7_ =l= 0 ;
c24_25_9__hi.. 1 - psi_0_1_0_ - (8 - (psi_bar_0_1_0_0_ + psi_bar_0_1_0_1_ + psi_bar_0_1_0_2_ + psi_bar_0_1_0_3_ + psi_bar_0_1_0_4_ + psi_bar_0_1_0_5_ + psi_bar_0_1_0_6_ + psi_bar_0_1_0_7_)) =l= 0 ;
c24_25_10__hi.. psi_0_1_1_ - psi_bar_0_1_1_0_ =l= 0 ;
c24_25_11__hi.. psi_0_1_1_ - psi_bar_0_1_1_1_ =l= 0 ;
c24_25_12__hi.. psi_0_1_1_ - psi_bar_0_1_1_2_ =l= 0 ;
c24_25_13__hi.. psi_0_1_1_ - psi_bar_0_1_1_3_ =l= 0 ;
c24_25_14__hi.. psi_0_1_1_ - psi_bar_0_1_1_4_ =l= 0 ;
c24_25_15__hi.. psi_0_1_1_ - psi_bar_0_1_1_5_ =l= 0 ;
c24_25_16__hi.. psi_0_1_1_ - psi_bar_0_1_1_6_ =l= 0 ;
c24_25_17__hi.. psi_0_1_1_ - psi_bar_0_1_1_7_ =l= 0 ;
c24_25_18__hi.. 1 - psi_0_1_1_ - (8 - (psi_bar_0_1_1_0_ + psi_bar_0_1_1_1_ + psi_bar_0_1_1_2_ + psi_bar_0_1_1_3_ + psi_bar_0_1_1_4_ + psi_bar_0_1_1_5_ + psi_bar_0_1_1_6_ + psi_bar_0_1_1_7_)) =l= 0 ;
c24_25_19__hi.. psi_0_1_2_ - psi_bar_0_1_2_0_ =l= 0 ;
c24_25_20__hi.. psi_0_1_2_ - psi_bar_0_1_2_1_ =l= 0 ;
c24_25_21__hi.. psi_0_1_2_ - psi_bar_0_1_2_2_ =l= 0 ;
c24_25_22__hi.. psi_0_1_2_ - psi_bar_0_1_2_3_ =l= 0 ;
c24_25_23__hi.. psi_0_1_2_ - psi_bar_0_1_2_4_ =l= 0 ;
c24_25_24__hi.. psi_0_1_2_ - psi_bar_0_1_2_5_ =l= 0 ;
c24_25_25__hi.. psi_0_1_2_ - psi_bar_0_1_2_6_ =l= 0 ;
c24_25_26__hi.. psi_0_1_2_ - psi_bar_0_1_2_7_ =l= 0 ;
c24_25_27__hi.. 1 - psi_0_1_2_ - (8 - (psi_bar_0_1_2_0_ + psi_bar_0_1_2_1_ + psi_bar_0_1_2_2_ + psi_bar_0_1_2_3_ + psi_bar_0_1_2_4_ + psi_bar_0_1_2_5_ + psi_bar_0_1_2_6_ + psi_bar_0_1_2_7_)) =l= 0 ;
segment_side_1__hi.. - (1 - omega_0_1_0_2_)*284.84001957628334 - (0 + y_0_1_ + (-290)) =l= 0 ;
segment_side_2__hi.. 0 + y_0_1_ + (-290) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_2_) =l= 0 ;
segment_side_3__hi.. - (1 - omega_0_1_0_3_)*227.86094703257993 - (-x_0_1_ + 0 + 60) =l= 0 ;
segment_side_4__hi.. -x_0_1_ + 0 + 60 - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_3_) =l= 0 ;
segment_side_5__hi.. - (1 - omega_0_1_0_4_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_6__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_4_) =l= 0 ;
segment_side_7__hi.. - (1 - omega_0_1_0_6_)*188.13585296742005 - (x_0_1_ + 0 + (-400)) =l= 0 ;
segment_side_8__hi.. x_0_1_ + 0 + (-400) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_6_) =l= 0 ;
segment_side_9__hi.. - (1 - omega_0_1_0_7_)*294.84001957628334 - (0 + y_0_1_ + (-300)) =l= 0 ;
segment_side_10__hi.. 0 + y_0_1_ + (-300) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_7_) =l= 0 ;
segment_side_11__hi.. - (1 - omega_0_1_0_9_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_12__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_9_) =l= 0 ;
segment_side_13__hi.. - (1 - omega_0_1_0_11_)*358.13585296742008 - (x_0_1_ + 0 + (-570)) =l= 0 ;
segment_side_14__hi.. x_0_1_ + 0 + (-570) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_11_) =l= 0 ;
segment_side_15__hi.. - (1 - omega_0_1_0_12_)*284.84001957628334 - (0 + y_0_1_ + (-290)) =l= 0 ;
segment_side_16__hi.. 0 + y_0_1_ + (-290) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_12_) =l= 0 ;
segment_side_17__hi.. - (1 - omega_0_1_0_14_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_18__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_14_) =l= 0 ;
segment_side_19__hi.. - (1 - omega_0_1_0_16_)*578.13585296742008 - (x_0_1_ + 0 + (-790)) =l= 0 ;
segment_side_20__hi.. x_0_1_ + 0 + (-790) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_16_) =l= 0 ;
segment_side_21__hi.. - (1 - omega_0_1_0_17_)*304.84001957628334 - (0 + y_0_1_ + (-310)) =l= 0 ;
segment_side_22__hi.. 0 + y_0_1_ + (-310) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_17_) =l= 0 ;
segment_side_23__hi.. - (1 - omega_0_1_0_19_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_24__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_19_) =l= 0 ;
segment_side_25__hi.. - (1 - omega_0_1_0_22_)*594.8400195762833 - (0 + y_0_1_ + (-600)) =l= 0 ;
segment_side_26__hi.. 0 + y_0_1_ + (-600) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_22_) =l= 0 ;
segment_side_27__hi.. - (1 - omega_0_1_0_23_)*217.86094703257993 - (-x_0_1_ + 0 + 70) =l= 0 ;
segment_side_28__hi.. -x_0_1_ + 0 + 70 - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_23_) =l= 0 ;
segment_side_29__hi.. - (1 - omega_0_1_0_24_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_30__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_24_) =l= 0 ;
segment_side_31__hi.. - (1 - omega_0_1_0_26_)*178.13585296742005 - (x_0_1_ + 0 + (-390)) =l= 0 ;
segment_side_32__hi.. x_0_1_ + 0 + (-390) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_26_) =l= 0 ;
segment_side_33__hi.. - (1 - omega_0_1_0_27_)*584.8400195762833 - (0 + y_0_1_ + (-590)) =l= 0 ;
segment_side_34__hi.. 0 + y_0_1_ + (-590) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_27_) =l= 0 ;
segment_side_35__hi.. - (1 - omega_0_1_0_29_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_36__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_29_) =l= 0 ;
segment_side_37__hi.. - (1 - omega_0_1_0_31_)*348.13585296742008 - (x_0_1_ + 0 + (-560)) =l= 0 ;
segment_side_38__hi.. x_0_1_ + 0 + (-560) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_31_) =l= 0 ;
segment_side_39__hi.. - (1 - omega_0_1_0_32_)*604.8400195762833 - (0 + y_0_1_ + (-610)) =l= 0 ;
segment_side_40__hi.. 0 + y_0_1_ + (-610) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_32_) =l= 0 ;
segment_side_41__hi.. - (1 - omega_0_1_0_34_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_42__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_34_) =l= 0 ;
segment_side_43__hi.. - (1 - omega_0_1_0_36_)*568.13585296742008 - (x_0_1_ + 0 + (-780)) =l= 0 ;
segment_side_44__hi.. x_0_1_ + 0 + (-780) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_36_) =l= 0 ;
segment_side_45__hi.. - (1 - omega_0_1_0_37_)*584.8400195762833 - (0 + y_0_1_ + (-590)) =l= 0 ;
segment_side_46__hi.. 0 + y_0_1_ + (-590) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_37_) =l= 0 ;
segment_side_47__hi.. - (1 - omega_0_1_0_39_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_48__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_39_) =l= 0 ;
segment_side_49__hi.. - (1 - omega_0_1_1_2_)*284.84001957628334 - (0 + y_0_1_ + (-290)) =l= 0 ;
segment_side_50__hi.. 0 + y_0_1_ + (-290) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_2_) =l= 0 ;
segment_side_51__hi.. - (1 - omega_0_1_1_3_)*227.86094703257993 - (-x_0_1_ + 0 + 60) =l= 0 ;
segment_side_52__hi.. -x_0_1_ + 0 + 60 - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_3_) =l= 0 ;
segment_side_53__hi.. - (1 - omega_0_1_1_4_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_54__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_4_) =l= 0 ;
segment_side_55__hi.. - (1 - omega_0_1_1_7_)*294.84001957628334 - (0 + y_0_1_ + (-300)) =l= 0 ;
segment_side_56__hi.. 0 + y_0_1_ + (-300) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_7_) =l= 0 ;
segment_side_57__hi.. - (1 - omega_0_1_1_8_)*27.860947032579929 - (-x_0_1_ + 0 + 260) =l= 0 ;
segment_side_58__hi.. -x_0_1_ + 0 + 260 - ((-9.9999999999999995e-07) + 48.135853967420047*omega_0_1_1_8_) =l= 0 ;
segment_side_59__hi.. - (1 - omega_0_1_1_9_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_60__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_9_) =l= 0 ;
segment_side_61__hi.. - (1 - omega_0_1_1_12_)*284.84001957628334 - (0 + y_0_1_ + (-290)) =l= 0 ;
segment_side_62__hi.. 0 + y_0_1_ + (-290) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_12_) =l= 0 ;
segment_side_63__hi.. - (1 - omega_0_1_1_13_)*0 - (-x_0_1_ + 0 + 470) =l= 0 ;
segment_side_64__hi.. -x_0_1_ + 0 + 470 - ((-9.9999999999999995e-07) + 258.13585396742008*omega_0_1_1_13_) =l= 0 ;
segment_side_65__hi.. - (1 - omega_0_1_1_14_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_66__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_14_) =l= 0 ;
segment_side_67__hi.. - (1 - omega_0_1_1_17_)*304.84001957628334 - (0 + y_0_1_ + (-310)) =l= 0 ;
segment_side_68__hi.. 0 + y_0_1_ + (-310) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_17_) =l= 0 ;
segment_side_69__hi.. - (1 - omega_0_1_1_18_)*0 - (-x_0_1_ + 0 + 650) =l= 0 ;
segment_side_70__hi.. -x_0_1_ + 0 + 650 - ((-9.9999999999999995e-07) + 438.13585396742008*omega_0_1_1_18_) =l= 0 ;
segment_side_71__hi.. - (1 - omega_0_1_1_19_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_72__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_19_) =l= 0 ;
segment_side_73__hi.. - (1 - omega_0_1_1_22_)*594.8400195762833 - (0 + y_0_1_ + (-600)) =l= 0 ;
segment_side_74__hi.. 0 + y_0_1_ + (-600) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_22_) =l= 0 ;
segment_side_75__hi.. - (1 - omega_0_1_1_23_)*217.86094703257993 - (-x_0_1_ + 0 + 70) =l= 0 ;
segment_side_76__hi.. -x_0_1_ + 0 + 70 - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_23_) =l= 0 ;
segment_side_77__hi.. - (1 - omega_0_1_1_24_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_78__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_24_) =l= 0 ;
segment_side_79__hi.. - (1 - omega_0_1_1_27_)*584.8400195762833 - (0 + y_0_1_ + (-590)) =l= 0 ;
segment_side_80__hi.. 0 + y_0_1_ + (-590) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_27_) =l= 0 ;
segment_side_81__hi.. - (1 - omega_0_1_1_28_)*17.860947032579929 - (-x_0_1_ + 0 + 270) =l= 0 ;
segment_side_82__hi.. -x_0_1_ + 0 + 270 - ((-9.9999999999999995e-07) + 58.135853967420047*omega_0_1_1_28_) =l= 0 ;
segment_side_83__hi.. - (1 - omega_0_1_1_29_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_84__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_29_) =l= 0 ;
segment_side_85__hi.. - (1 - omega_0_1_1_32_)*604.8400195762833 - (0 + y_0_1_ + (-610)) =l= 0 ;
segment_side_86__hi.. 0 + y_0_1_ + (-610) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_32_) =l= 0 ;
segment_side_87__hi.. - (1 - omega_0_1_1_33_)*0 - (-x_0_1_ + 0 + 460) =l= 0 ;
segment_side_88__hi.. -x_0_1_ + 0 + 460 - ((-9.9999999999999995e-07) + 248.13585396742005*omega_0_1_1_33_) =l= 0 ;
segment_side_89__hi.. - (1 - omega_0_1_1_34_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_90__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_34_) =l= 0 ;
segment_side_91__hi.. - (1 - omega_0_1_1_37_)*584.8400195762833 - (0 + y_0_1_ + (-590)) =l= 0 ;
segment_side_92__hi.. 0 + y_0_1_ + (-590) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_37_) =l= 0 ;
segment_side_93__hi.. - (1 - omega_0_1_1_38_)*0 - (-x_0_1_ + 0 + 650) =l= 0 ;
segment_side_94__hi.. -x_0_1_ + 0 + 650 - ((-9.9999999999999995e-07) + 438.13585396742008*omega_0_1_1_38_) =l= 0 ;
segment_side_95__hi.. - (1 - omega_0_1_1_39_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_96__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_39_) =l= 0 ;
segment_side_97__hi.. - (1 - omega_0_1_2_2_)*284.84001957628334 - (0 + y_0_1_ + (-290)) =l= 0 ;
segment_side_98__hi.. 0 + y_0_1_ + (-290) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_2_) =l= 0 ;
segment_side_99__hi.. - (1 - omega_0_1_2_3_)*227.86094703257993 - (-x_0_1_ + 0 + 60) =l= 0 ;
segment_side_100__hi.. -x_0_1_ + 0 + 60 - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_3_) =l= 0 ;
segment_side_101__hi.. - (1 - omega_0_1_2_4_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_102__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_4_) =l= 0 ;
segment_side_103__hi.. - (1 - omega_0_1_2_7_)*294.84001957628334 - (0 + y_0_1_ + (-300)) =l= 0 ;
segment_side_104__hi.. 0 + y_0_1_ + (-300) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_7_) =l= 0 ;
segment_side_105__hi.. - (1 - omega_0_1_2_8_)*27.860947032579929 - (-x_0_1_ + 0 + 260) =l= 0 ;
segment_side_106__hi.. -x_0_1_ + 0 + 260 - ((-9.9999999999999995e-07) + 48.135853967420047*omega_0_1_2_8_) =l= 0 ;
segment_side_107__hi.. - (1 - omega_0_1_2_9_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_108__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_9_) =l= 0 ;
segment_side_109__hi.. - (1 - omega_0_1_2_12_)*284.84001957628334 - (0 + y_0_1_ + (-290)) =l= 0 ;
segment_side_110__hi.. 0 + y_0_1_ + (-290) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_12_) =l= 0 ;
segment_side_111__hi.. - (1 - omega_0_1_2_13_)*0 - (-x_0_1_ + 0 + 470) =l= 0 ;
segment_side_112__hi.. -x_0_1_ + 0 + 470 - ((-9.9999999999999995e-07) + 258.13585396742008*omega_0_1_2_13_) =l= 0 ;
segment_side_113__hi.. - (1 - omega_0_1_2_14_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_114__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_14_) =l= 0 ;
segment_side_115__hi.. - (1 - omega_0_1_2_17_)*304.84001957628334 - (0 + y_0_1_ + (-310)) =l= 0 ;
segment_side_116__hi.. 0 + y_0_1_ + (-310) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_17_) =l= 0 ;
segment_side_117__hi.. - (1 - omega_0_1_2_18_)*0 - (-x_0_1_ + 0 + 650) =l= 0 ;
segment_side_118__hi.. -x_0_1_ + 0 + 650 - ((-9.9999999999999995e-07) + 438.13585396742008*omega_0_1_2_18_) =l= 0 ;
segment_side_119__hi.. - (1 - omega_0_1_2_19_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_120__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_19_) =l= 0 ;
segment_side_121__hi.. - (1 - omega_0_1_2_22_)*594.8400195762833 - (0 + y_0_1_ + (-600)) =l= 0 ;
segment_side_122__hi.. 0 + y_0_1_ + (-600) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_22_) =l= 0 ;
segment_side_123__hi.. - (1 - omega_0_1_2_23_)*217.86094703257993 - (-x_0_1_ + 0 + 70) =l= 0 ;
segment_side_124__hi.. -x_0_1_ + 0 + 70 - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_23_) =l= 0 ;
segment_side_125__hi.. - (1 - omega_0_1_2_24_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_126__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_24_) =l= 0 ;
segment_side_127__hi.. - (1 - omega_0_1_2_27_)*584.8400195762833 - (0 + y_0_1_ + (-590)) =l= 0 ;
segment_side_128__hi.. 0 + y_0_1_ + (-590) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_27_) =l= 0 ;
segment_side_129__hi.. - (1 - omega_0_1_2_28_)*17.860947032579929 - (-x_0_1_ + 0 + 270) =l= 0 ;
segment_side_130__hi.. -x_0_1_ + 0 + 270 - ((-9.9999999999999995e-07) + 58.135853967420047*omega_0_1_2_28_) =l= 0 ;
segment_side_131__hi.. - (1 - omega_0_1_2_29_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_132__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_29_) =l= 0 ;
segment_side_133__hi.. - (1 - omega_0_1_2_32_)*604.8400195762833 - (0 + y_0_1_ + (-610)) =l= 0 ;
segment_side_134__hi.. 0 + y_0_1_ + (-610) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_32_) =l= 0 ;
segment_side_135__hi.. - (1 - omega_0_1_2_33_)*0 - (-x_0_1_ + 0 + 460) =l= 0 ;
segment_side_136__hi.. -x_0_1_ + 0 + 460 - ((-9.9999999999999995e-07) + 248.13585396742005*omega_0_1_2_33_) =l= 0 ;
segment_side_137__hi.. - (1 - omega_0_1_2_34_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_138__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_34_) =l= 0 ;
segment_side_139__hi.. - (1 - omega_0_1_2_37_)*584.8400195762833 - (0 + y_0_1_ + (-590)) =l= 0 ;
segment_side_140__hi.. 0 + y_0_1_ + (-590) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_37_) =l= 0 ;
segment_side_141__hi.. - (1 - omega_0_1_2_38_)*0 - (-x_0_1_ + 0 + 650) =l= 0 ;
segment_side_142__hi.. -x_0_1_ + 0 + 650 - ((-9.9999999999999995e-07) + 438.13585396742008*omega_0_1_2_38_) =l= 0 ;
segment_side_143__hi.. - (1 - omega_0_1_2_39_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_144__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_39_) =l= 0 ;
c10_select_1__hi.. counts_0_1_0_ - psi_0_1_0_ =l= 0 ;
c10_select_2__hi.. counts_0_1_0_ + (-1) =l= 0 ;
c10_select_3__hi.. counts_0_1_1_ - psi_0_1_1_ =l= 0 ;
c10_select_4__hi.. counts_0_1_1_ + (-1) =l= 0 ;
c10_select_5__hi.. counts_0_1_2_ - psi_0_1_2_ =l= 0 ;
c10_select_6__hi.. counts_0_1_2_ + (-1) =l= 0 ;
c13_symmetry_1_.. Sm_0_1_0_1_ - Sm_0_1_1_0_ =e= 0 ;
c13_symmetry_2_.. Sp_0_1_0_1_ - Sp_0_1_1_0_ =e= 0 ;
c13_symmetry_3_.. Ym_0_1_0_1_ - Ym_0_1_1_0_ =e= 0 ;
c13_symmetry_4_.. Sm_0_1_0_2_ - Sm_0_1_2_0_ =e= 0 ;
c13_symmetry_5_.. Sp_0_1_0_2_ - Sp_0_1_2_0_ =e= 0 ;
c13_symmetry_6_.. Ym_0_1_0_2_ - Ym_0_1_2_0_ =e= 0 ;
c13_symmetry_7_.. Sm_0_1_0_3_ - Sm_0_1_3_0_ =e= 0 ;
c13_symmetry_8_.. Sp_0_1_0_3_ - Sp_0_1_3_0_ =e= 0 ;
c13_symmetry_9_.. Ym_0_1_0_3_ - Ym_0_1_3_0_ =e= 0 ;
c13_symmetry_10_.. Sm_0_1_1_2_ - Sm_0_1_2_1_ =e= 0 ;
c13_symmetry_11_.. Sp_0_1_1_2_ - Sp_0_1_2_1_ =e= 0 ;
c13_symmetry_12_.. Ym_0_1_1_2_ - Ym_0_1_2_1_ =e= 0 ;
c13_symmetry_13_.. Sm_0_1_1_3_ - Sm_0_1_3_1_ =e= 0 ;
c13_symmetry_14_.. Sp_0_1_1_3_ - Sp_0_1_3_1_ =e= 0 ;
c13_symmetry_15_.. Ym_0_1_1_3_ - Ym_0_1_3_1_ =e= 0 ;
c13_symmetry_16_.. Sm_0_1_2_3_ - Sm_0_1_3_2_ =e= 0 ;
c13_symmetry_17_.. Sp_0_1_2_3_ - Sp_0_1_3_2_ =e= 0 ;
c13_symmetry_18_.. Ym_0_1_2_3_ - Ym_0_1_3_2_ =e= 0 ;
c13_symmetry_19_.. Sm_1_1_0_1_ - Sm_1_1_1_0_ =e= 0 ;
c13_symmetry_20_.. Sp_1_1_0_1_ - Sp_1_1_1_0_ =e= 0 ;
c13_symmetry_21_.. Ym_1_1_0_1_ - Ym_1_1_1_0_ =e= 0 ;
c13_symmetry_22_.. Sm_1_1_0_2_ - Sm_1_1_2_0_ =e= 0 ;
c13_symmetry_23_.. Sp_1_1_0_2_ - Sp_1_1_2_0_ =e= 0 ;
c13_symmetry_24_.. Ym_1_1_0_2_ - Ym_1_1_2_0_ =e= 0 ;
c13_symmetry_25_.. Sm_1_1_0_3_ - Sm_1_1_3_0_ =e= 0 ;
c13_symmetry_26_.. Sp_1_1_0_3_ - Sp_1_1_3_0_ =e= 0 ;
c13_symmetry_27_.. Ym_1_1_0_3_ - Ym_1_1_3_0_ =e= 0 ;
c13_symmetry_28_.. Sm_1_1_1_2_ - Sm_1_1_2_1_ =e= 0 ;
c13_symmetry_29_.. Sp_1_1_1_2_ - Sp_1_1_2_1_ =e= 0 ;
c13_symmetry_30_.. Ym_1_1_1_2_ - Ym_1_1_2_1_ =e= 0 ;
c13_symmetry_31_.. Sm_1_1_1_3_ - Sm_1_1_3_1_ =e= 0 ;
c13_symmetry_32_.. Sp_1_1_1_3_ - Sp_1_1_3_1_ =e= 0 ;
c13_symmetry_33_.. Ym_1_1_1_3_ - Ym_1_1_3_1_ =e= 0 ;
c13_symmetry_34_.. Sm_1_1_2_3_ - Sm_1_1_3_2_ =e= 0 ;
c13_symmetry_35_.. Sp_1_1_2_3_ - Sp_1_1_3_2_ =e= 0 ;
c13_symmetry_36_.. Ym_1_1_2_3_ - Ym_1_1_3_2_ =e= 0 ;
c13_symmetry_37_.. Sm_2_1_0_1_ - Sm_2_1_1_0_ =e= 0 ;
c13_symmetry_38_.. Sp_2_1_0_1_ - Sp_2_1_1_0_ =e= 0 ;
c13_symmetry_39_.. Ym_2_1_0_1_ - Ym_2_1_1_0_ =e= 0 ;
c13_symmetry_40_.. Sm_2_1_0_2_ - Sm_2_1_2_0_ =e= 0 ;
c13_symmetry_41_.. Sp_2_1_0_2_ - Sp_2_1_2_0_ =e= 0 ;
c13_symmetry_42_.. Ym_2_1_0_2_ - Ym_2_1_2_0_ =e= 0 ;
c13_symmetry_43_.. Sm_2_1_0_3_ - Sm_2_1_3_0_ =e= 0 ;
c13_symmetry_44_.. Sp_2_1_0_3_ - Sp_2_1_3_0_ =e= 0 ;
c13_symmetry_45_.. Ym_2_1_0_3_ - Ym_2_1_3_0_ =e= 0 ;
c13_symmetry_46_.. Sm_2_1_1_2_ - Sm_2_1_2_1_ =e= 0 ;
c13_symmetry_47_.. Sp_2_1_1_2_ - Sp_2_1_2_1_ =e= 0 ;
c13_symmetry_48_.. Ym_2_1_1_2_ - Ym_2_1_2_1_ =e= 0 ;
c13_symmetry_49_.. Sm_2_1_1_3_ - Sm_2_1_3_1_ =e= 0 ;
c13_symmetry_50_.. Sp_2_1_1_3_ - Sp_2_1_3_1_ =e= 0 ;
c13_symmetry_51_.. Ym_2_1_1_3_ - Ym_2_1_3_1_ =e= 0 ;
c13_symmetry_52_.. Sm_2_1_2_3_ - Sm_2_1_3_2_ =e= 0 ;
c13_symmetry_53_.. Sp_2_1_2_3_ - Sp_2_1_3_2_ =e= 0 ;
c13_symmetry_54_.. Ym_2_1_2_3_ - Ym_2_1_3_2_ =e= 0 ;
c13_predict_0_1_0_0_.. Sm_0_1_0_0_ =e= 8.084767057458519 ;
c13_predict_0_1_0_1_.. Sm_0_1_0_1_ =e= -3.5815522824873547 ;
c13_predict_0_1_0_2_.. Sm_0_1_0_2_ =e= 4.8447005972987558 ;
c13_predict_0_1_0_3_.. Sm_0_1_0_3_ =e= -1.558446007563879 ;
c13_predict_0_1_1_0_.. Sm_0_1_1_0_ =e= -3.5815522824873547 ;
c13_predict_0_1_1_1_.. Sm_0_1_1_1_ =e= 4.432766795110484 ;
c13_predict_0_1_1_2_.. Sm_0_1_1_2_ =e= -1.506003360759719 ;
c13_predict_0_1_1_3_.. Sm_0_1_1_3_ =e= 2.8214157711313637 ;
c13_predict_0_1_2_0_.. Sm_0_1_2_0_ =e= 4.8447005972987558 ;
c13_predict_0_1_2_1_.. Sm_0_1_2_1_ =e= -1.506003360759719 ;
c13_predict_0_1_2_2_.. Sm_0_1_2_2_ =e= 3.8272171446919145 ;
c13_predict_0_1_2_3_.. Sm_0_1_2_3_ =e= -0.52927183165483038 ;
c13_predict_0_1_3_0_.. Sm_0_1_3_0_ =e= -1.558446007563879 ;
c13_predict_0_1_3_1_.. Sm_0_1_3_1_ =e= 2.8214157711313637 ;
c13_predict_0_1_3_2_.. Sm_0_1_3_2_ =e= -0.52927183165483038 ;
c13_predict_0_1_3_3_.. Sm_0_1_3_3_ =e= 2.487536491699512 ;
c13_predict_1_1_0_0_.. Sm_1_1_0_0_ =e= 90.25930490131621 ;
c13_predict_1_1_0_1_.. Sm_1_1_0_1_ =e= -8.009596376633595 ;
c13_predict_1_1_0_2_.. Sm_1_1_0_2_ =e= 22.781007924378223 ;
c13_predict_1_1_0_3_.. Sm_1_1_0_3_ =e= -1.413146315365301 ;
c13_predict_1_1_1_0_.. Sm_1_1_1_0_ =e= -8.009596376633595 ;
c13_predict_1_1_1_1_.. Sm_1_1_1_1_ =e= 198.95591430321298 ;
c13_predict_1_1_1_2_.. Sm_1_1_1_2_ =e= -1.5570565872927995 ;
c13_predict_1_1_1_3_.. Sm_1_1_1_3_ =e= 47.36130345693545 ;
c13_predict_1_1_2_0_.. Sm_1_1_2_0_ =e= 22.781007924378223 ;
c13_predict_1_1_2_1_.. Sm_1_1_2_1_ =e= -1.5570565872927995 ;
c13_predict_1_1_2_2_.. Sm_1_1_2_2_ =e= 8.412365137570438 ;
c13_predict_1_1_2_3_.. Sm_1_1_2_3_ =e= -0.2774161616831423 ;
c13_predict_1_1_3_0_.. Sm_1_1_3_0_ =e= -1.413146315365301 ;
c13_predict_1_1_3_1_.. Sm_1_1_3_1_ =e= 47.36130345693545 ;
c13_predict_1_1_3_2_.. Sm_1_1_3_2_ =e= -0.2774161616831423 ;
c13_predict_1_1_3_3_.. Sm_1_1_3_3_ =e= 16.565142890543726 ;
c13_predict_2_1_0_0_.. Sm_2_1_0_0_ =e= 89.00675865986406 ;
c13_predict_2_1_0_1_.. Sm_2_1_0_1_ =e= -4.698055500415936 ;
c13_predict_2_1_0_2_.. Sm_2_1_0_2_ =e= 22.51818851325207 ;
c13_predict_2_1_0_3_.. Sm_2_1_0_3_ =e= -0.83908484298022967 ;
c13_predict_2_1_1_0_.. Sm_2_1_1_0_ =e= -4.698055500415936 ;
c13_predict_2_1_1_1_.. Sm_2_1_1_1_ =e= 186.78197797395399 ;
c13_predict_2_1_1_2_.. Sm_2_1_1_2_ =e= -0.9242543241007873 ;
c13_predict_2_1_1_3_.. Sm_2_1_1_3_ =e= 45.512344724264317 ;
c13_predict_2_1_2_0_.. Sm_2_1_2_0_ =e= 22.51818851325207 ;
c13_predict_2_1_2_1_.. Sm_2_1_2_1_ =e= -0.9242543241007873 ;
c13_predict_2_1_2_2_.. Sm_2_1_2_2_ =e= 8.345031228570256 ;
c13_predict_2_1_2_3_.. Sm_2_1_2_3_ =e= -0.23213465097174327 ;
c13_predict_2_1_3_0_.. Sm_2_1_3_0_ =e= -0.83908484298022967 ;
c13_predict_2_1_3_1_.. Sm_2_1_3_1_ =e= 45.512344724264317 ;
c13_predict_2_1_3_2_.. Sm_2_1_3_2_ =e= -0.23213465097174327 ;
c13_predict_2_1_3_3_.. Sm_2_1_3_3_ =e= 16.606995463121763 ;
c13_prior_inverse_0_1_0_0_.. Sm_0_1_0_0_*Ym_0_1_0_0_ + Sm_0_1_0_1_*Ym_0_1_1_0_ + Sm_0_1_0_2_*Ym_0_1_2_0_ + Sm_0_1_0_3_*Ym_0_1_3_0_ =e= 1 ;
c13_prior_inverse_0_1_0_1_.. Sm_0_1_0_0_*Ym_0_1_0_1_ + Sm_0_1_0_1_*Ym_0_1_1_1_ + Sm_0_1_0_2_*Ym_0_1_2_1_ + Sm_0_1_0_3_*Ym_0_1_3_1_ =e= 0 ;
c13_prior_inverse_0_1_0_2_.. Sm_0_1_0_0_*Ym_0_1_0_2_ + Sm_0_1_0_1_*Ym_0_1_1_2_ + Sm_0_1_0_2_*Ym_0_1_2_2_ + Sm_0_1_0_3_*Ym_0_1_3_2_ =e= 0 ;
c13_prior_inverse_0_1_0_3_.. Sm_0_1_0_0_*Ym_0_1_0_3_ + Sm_0_1_0_1_*Ym_0_1_1_3_ + Sm_0_1_0_2_*Ym_0_1_2_3_ + Sm_0_1_0_3_*Ym_0_1_3_3_ =e= 0 ;
c13_prior_inverse_0_1_1_0_.. Sm_0_1_1_0_*Ym_0_1_0_0_ + Sm_0_1_1_1_*Ym_0_1_1_0_ + Sm_0_1_1_2_*Ym_0_1_2_0_ + Sm_0_1_1_3_*Ym_0_1_3_0_ =e= 0 ;
c13_prior_inverse_0_1_1_1_.. Sm_0_1_1_0_*Ym_0_1_0_1_ + Sm_0_1_1_1_*Ym_0_1_1_1_ + Sm_0_1_1_2_*Ym_0_1_2_1_ + Sm_0_1_1_3_*Ym_0_1_3_1_ =e= 1 ;
c13_prior_inverse_0_1_1_2_.. Sm_0_1_1_0_*Ym_0_1_0_2_ + Sm_0_1_1_1_*Ym_0_1_1_2_ + Sm_0_1_1_2_*Ym_0_1_2_2_ + Sm_0_1_1_3_*Ym_0_1_3_2_ =e= 0 ;
c13_prior_inverse_0_1_1_3_.. Sm_0_1_1_0_*Ym_0_1_0_3_ + Sm_0_1_1_1_*Ym_0_1_1_3_ + Sm_0_1_1_2_*Ym_0_1_2_3_ + Sm_0_1_1_3_*Ym_0_1_3_3_ =e= 0 ;
c13_prior_inverse_0_1_2_0_.. Sm_0_1_2_0_*Ym_0_1_0_0_ + Sm_0_1_2_1_*Ym_0_1_1_0_ + Sm_0_1_2_2_*Ym_0_1_2_0_ + Sm_0_1_2_3_*Ym_0_1_3_0_ =e= 0 ;
c13_prior_inverse_0_1_2_1_.. Sm_0_1_2_0_*Ym_0_1_0_1_ + Sm_0_1_2_1_*Ym_0_1_1_1_ + Sm_0_1_2_2_*Ym_0_1_2_1_ + Sm_0_1_2_3_*Ym_0_1_3_1_ =e= 0 ;
c13_prior_inverse_0_1_2_2_.. Sm_0_1_2_0_*Ym_0_1_0_2_ + Sm_0_1_2_1_*Ym_0_1_1_2_ + Sm_0_1_2_2_*Ym_0_1_2_2_ + Sm_0_1_2_3_*Ym_0_1_3_2_ =e= 1 ;
c13_prior_inverse_0_1_2_3_.. Sm_0_1_2_0_*Ym_0_1_0_3_ + Sm_0_1_2_1_*Ym_0_1_1_3_ + Sm_0_1_2_2_*Ym_0_1_2_3_ + Sm_0_1_2_3_*Ym_0_1_3_3_ =e= 0 ;
c13_prior_inverse_0_1_3_0_.. Sm_0_1_3_0_*Ym_0_1_0_0_ + Sm_0_1_3_1_*Ym_0_1_1_0_ + Sm_0_1_3_2_*Ym_0_1_2_0_ + Sm_0_1_3_3_*Ym_0_1_3_0_ =e= 0 ;
c13_prior_inverse_0_1_3_1_.. Sm_0_1_3_0_*Ym_0_1_0_1_ + Sm_0_1_3_1_*Ym_0_1_1_1_ + Sm_0_1_3_2_*Ym_0_1_2_1_ + Sm_0_1_3_3_*Ym_0_1_3_1_ =e= 0 ;
c13_prior_inverse_0_1_3_2_.. Sm_0_1_3_0_*Ym_0_1_0_2_ + Sm_0_1_3_1_*Ym_0_1_1_2_ + Sm_0_1_3_2_*Ym_0_1_2_2_ + Sm_0_1_3_3_*Ym_0_1_3_2_ =e= 0 ;
c13_prior_inverse_0_1_3_3_.. Sm_0_1_3_0_*Ym_0_1_0_3_ + Sm_0_1_3_1_*Ym_0_1_1_3_ + Sm_0_1_3_2_*Ym_0_1_2_3_ + Sm_0_1_3_3_*Ym_0_1_3_3_ =e= 1 ;
c13_prior_inverse_1_1_0_0_.. Sm_1_1_0_0_*Ym_1_1_0_0_ + Sm_1_1_0_1_*Ym_1_1_1_0_ + Sm_1_1_0_2_*Ym_1_1_2_0_ + Sm_1_1_0_3_*Ym_1_1_3_0_ =e= 1 ;
c13_prior_inverse_1_1_0_1_.. Sm_1_1_0_0_*Ym_1_1_0_1_ + Sm_1_1_0_1_*Ym_1_1_1_1_ + Sm_1_1_0_2_*Ym_1_1_2_1_ + Sm_1_1_0_3_*Ym_1_1_3_1_ =e= 0 ;
c13_prior_inverse_1_1_0_2_.. Sm_1_1_0_0_*Ym_1_1_0_2_ + Sm_1_1_0_1_*Ym_1_1_1_2_ + Sm_1_1_0_2_*Ym_1_1_2_2_ + Sm_1_1_0_3_*Ym_1_1_3_2_ =e= 0 ;
c13_prior_inverse_1_1_0_3_.. Sm_1_1_0_0_*Ym_1_1_0_3_ + Sm_1_1_0_1_*Ym_1_1_1_3_ + Sm_1_1_0_2_*Ym_1_1_2_3_ + Sm_1_1_0_3_*Ym_1_1_3_3_ =e= 0 ;
c13_prior_inverse_1_1_1_0_.. Sm_1_1_1_0_*Ym_1_1_0_0_ + Sm_1_1_1_1_*Ym_1_1_1_0_ + Sm_1_1_1_2_*Ym_1_1_2_0_ + Sm_1_1_1_3_*Ym_1_1_3_0_ =e= 0 ;
c13_prior_inverse_1_1_1_1_.. Sm_1_1_1_0_*Ym_1_1_0_1_ + Sm_1_1_1_1_*Ym_1_1_1_1_ + Sm_1_1_1_2_*Ym_1_1_2_1_ + Sm_1_1_1_3_*Ym_1_1_3_1_ =e= 1 ;
c13_prior_inverse_1_1_1_2_.. Sm_1_1_1_0_*Ym_1_1_0_2_ + Sm_1_1_1_1_*Ym_1_1_1_2_ + Sm_1_1_1_2_*Ym_1_1_2_2_ + Sm_1_1_1_3_*Ym_1_1_3_2_ =e= 0 ;
c13_prior_inverse_1_1_1_3_.. Sm_1_1_1_0_*Ym_1_1_0_3_ + Sm_1_1_1_1_*Ym_1_1_1_3_ + Sm_1_1_1_2_*Ym_1_1_2_3_ + Sm_1_1_1_3_*Ym_1_1_3_3_ =e= 0 ;
c13_prior_inverse_1_1_2_0_.. Sm_1_1_2_0_*Ym_1_1_0_0_ + Sm_1_1_2_1_*Ym_1_1_1_0_ + Sm_1_1_2_2_*Ym_1_1_2_0_ + Sm_1_1_2_3_*Ym_1_1_3_0_ =e= 0 ;
c13_prior_inverse_1_1_2_1_.. Sm_1_1_2_0_*Ym_1_1_0_1_ + Sm_1_1_2_1_*Ym_1_1_1_1_ + Sm_1_1_2_2_*Ym_1_1_2_1_ + Sm_1_1_2_3_*Ym_1_1_3_1_ =e= 0 ;
c13_prior_inverse_1_1_2_2_.. Sm_1_1_2_0_*Ym_1_1_0_2_ + Sm_1_1_2_1_*Ym_1_1_1_2_ + Sm_1_1_2_2_*Ym_1_1_2_2_ + Sm_1_1_2_3_*Ym_1_1_3_2_ =e= 1 ;
c13_prior_inverse_1_1_2_3_.. Sm_1_1_2_0_*Ym_1_1_0_3_ + Sm_1_1_2_1_*Ym_1_1_1_3_ + Sm_1_1_2_2_*Ym_1_1_2_3_ + Sm_1_1_2_3_*Ym_1_1_3_3_ =e= 0 ;
c13_prior_inverse_1_1_3_0_.. Sm_1_1_3_0_*Ym_1_1_0_0_ + Sm_1_1_3_1_*Ym_1_1_1_0_ + Sm_1_1_3_2_*Ym_1_1_2_0_ + Sm_1_1_3_3_*Ym_1_1_3_0_ =e= 0 ;
c13_prior_inverse_1_1_3_1_.. Sm_1_1_3_0_*Ym_1_1_0_1_ + Sm_1_1_3_1_*Ym_1_1_1_1_ + Sm_1_1_3_2_*Ym_1_1_2_1_ + Sm_1_1_3_3_*Ym_1_1_3_1_ =e= 0 ;
c13_prior_inverse_1_1_3_2_.. Sm_1_1_3_0_*Ym_1_1_0_2_ + Sm_1_1_3_1_*Ym_1_1_1_2_ + Sm_1_1_3_2_*Ym_1_1_2_2_ + Sm_1_1_3_3_*Ym_1_1_3_2_ =e= 0 ;
c13_prior_inverse_1_1_3_3_.. Sm_1_1_3_0_*Ym_1_1_0_3_ + Sm_1_1_3_1_*Ym_1_1_1_3_ + Sm_1_1_3_2_*Ym_1_1_2_3_ + Sm_1_1_3_3_*Ym_1_1_3_3_ =e= 1 ;
c13_prior_inverse_2_1_0_0_.. Sm_2_1_0_0_*Ym_2_1_0_0_ + Sm_2_1_0_1_*Ym_2_1_1_0_ + Sm_2_1_0_2_*Ym_2_1_2_0_ + Sm_2_1_0_3_*Ym_2_1_3_0_ =e= 1 ;
c13_prior_inverse_2_1_0_1_.. Sm_2_1_0_0_*Ym_2_1_0_1_ + Sm_2_1_0_1_*Ym_2_1_1_1_ + Sm_2_1_0_2_*Ym_2_1_2_1_ + Sm_2_1_0_3_*Ym_2_1_3_1_ =e= 0 ;
c13_prior_inverse_2_1_0_2_.. Sm_2_1_0_0_*Ym_2_1_0_2_ + Sm_2_1_0_1_*Ym_2_1_1_2_ + Sm_2_1_0_2_*Ym_2_1_2_2_ + Sm_2_1_0_3_*Ym_2_1_3_2_ =e= 0 ;
c13_prior_inverse_2_1_0_3_.. Sm_2_1_0_0_*Ym_2_1_0_3_ + Sm_2_1_0_1_*Ym_2_1_1_3_ + Sm_2_1_0_2_*Ym_2_1_2_3_ + Sm_2_1_0_3_*Ym_2_1_3_3_ =e= 0 ;
c13_prior_inverse_2_1_1_0_.. Sm_2_1_1_0_*Ym_2_1_0_0_ + Sm_2_1_1_1_*Ym_2_1_1_0_ + Sm_2_1_1_2_*Ym_2_1_2_0_ + Sm_2_1_1_3_*Ym_2_1_3_0_ =e= 0 ;
c13_prior_inverse_2_1_1_1_.. Sm_2_1_1_0_*Ym_2_1_0_1_ + Sm_2_1_1_1_*Ym_2_1_1_1_ + Sm_2_1_1_2_*Ym_2_1_2_1_ + Sm_2_1_1_3_*Ym_2_1_3_1_ =e= 1 ;
c13_prior_inverse_2_1_1_2_.. Sm_2_1_1_0_*Ym_2_1_0_2_ + Sm_2_1_1_1_*Ym_2_1_1_2_ + Sm_2_1_1_2_*Ym_2_1_2_2_ + Sm_2_1_1_3_*Ym_2_1_3_2_ =e= 0 ;
c13_prior_inverse_2_1_1_3_.. Sm_2_1_1_0_*Ym_2_1_0_3_ + Sm_2_1_1_1_*Ym_2_1_1_3_ + Sm_2_1_1_2_*Ym_2_1_2_3_ + Sm_2_1_1_3_*Ym_2_1_3_3_ =e= 0 ;
c13_prior_inverse_2_1_2_0_.. Sm_2_1_2_0_*Ym_2_1_0_0_ + Sm_2_1_2_1_*Ym_2_1_1_0_ + Sm_2_1_2_2_*Ym_2_1_2_0_ + Sm_2_1_2_3_*Ym_2_1_3_0_ =e= 0 ;
c13_prior_inverse_2_1_2_1_.. Sm_2_1_2_0_*Ym_2_1_0_1_ + Sm_2_1_2_1_*Ym_2_1_1_1_ + Sm_2_1_2_2_*Ym_2_1_2_1_ + Sm_2_1_2_3_*Ym_2_1_3_1_ =e= 0 ;
c13_prior_inverse_2_1_2_2_.. Sm_2_1_2_0_*Ym_2_1_0_2_ + Sm_2_1_2_1_*Ym_2_1_1_2_ + Sm_2_1_2_2_*Ym_2_1_2_2_ + Sm_2_1_2_3_*Ym_2_1_3_2_ =e= 1 ;
c13_prior_inverse_2_1_2_3_.. Sm_2_1_2_0_*Ym_2_1_0_3_ + Sm_2_1_2_1_*Ym_2_1_1_3_ + Sm_2_1_2_2_*Ym_2_1_2_3_ + Sm_2_1_2_3_*Ym_2_1_3_3_ =e= 0 ;
c13_prior_inverse_2_1_3_0_.. Sm_2_1_3_0_*Ym_2_1_0_0_ + Sm_2_1_3_1_*Ym_2_1_1_0_ + Sm_2_1_3_2_*Ym_2_1_2_0_ + Sm_2_1_3_3_*Ym_2_1_3_0_ =e= 0 ;
c13_prior_inverse_2_1_3_1_.. Sm_2_1_3_0_*Ym_2_1_0_1_ + Sm_2_1_3_1_*Ym_2_1_1_1_ + Sm_2_1_3_2_*Ym_2_1_2_1_ + Sm_2_1_3_3_*Ym_2_1_3_1_ =e= 0 ;
c13_prior_inverse_2_1_3_2_.. Sm_2_1_3_0_*Ym_2_1_0_2_ + Sm_2_1_3_1_*Ym_2_1_1_2_ + Sm_2_1_3_2_*Ym_2_1_2_2_ + Sm_2_1_3_3_*Ym_2_1_3_2_ =e= 0 ;
c13_prior_inverse_2_1_3_3_.. Sm_2_1_3_0_*Ym_2_1_0_3_ + Sm_2_1_3_1_*Ym_2_1_1_3_ + Sm_2_1_3_2_*Ym_2_1_2_3_ + Sm_2_1_3_3_*Ym_2_1_3_3_ =e= 1 ;
lift_1_.. q_0_1_0_ - ((230.92411665124405 - x_0_1_)*(230.92411665124405 - x_0_1_) + (63.919646628092266 - y_0_1_)*(63.919646628092266 - y_0_1_) + 1.0000000000000001e-09) =e= 0 ;
lift_2_.. c2t_0_1_0_*q_0_1_0_ - ((230.92411665124405 - x_0_1_)*(230.92411665124405 - x_0_1_) - (63.919646628092266 - y_0_1_)*(63.919646628092266 - y_0_1_)) =e= 0 ;
lift_3_.. s2t_0_1_0_*q_0_1_0_ - 2*(230.92411665124405 - x_0_1_)*(63.919646628092266 - y_0_1_) =e= 0 ;
lift_4_.. ecc_0_1_0_*(q_0_1_0_ + 10000) - 0.5*(q_0_1_0_ + 10000 + 0.99863016069851318*(q_0_1_0_ + (-10000))) =e= 0 ;
lift_5_.. ((-0.99862828166482709)*(230.92411665124405 - x_0_1_)*(230.92411665124405 - x_0_1_) + (q_0_1_0_ + 10000 + 100)*ecc_0_1_0_*0.5*(1 + 0.99863016069851318*c2t_0_1_0_))*W_0_1_0_0_ + ((-0.99862828166482709)*(230.92411665124405 - x_0_1_)*(63.919646628092266 - y_0_1_) + (q_0_1_0_ + 10000 + 100)*ecc_0_1_0_*0.5*0.99863016069851318*s2t_0_1_0_)*W_0_1_0_1_ =e= 1 ;
lift_6_.. ((-0.99862828166482709)*(230.92411665124405 - x_0_1_)*(230.92411665124405 - x_0_1_) + (q_0_1_0_ + 10000 + 100)*ecc_0_1_0_*0.5*(1 + 0.99863016069851318*c2t_0_1_0_))*W_0_1_0_1_ + ((-0.99862828166482709)*(230.92411665124405 - x_0_1_)*(63.919646628092266 - y_0_1_) + (q_0_1_0_ + 10000 + 100)*ecc_0_1_0_*0.5*0.99863016069851318*s2t_0_1_0_)*W_0_1_0_2_ =e= 0 ;
lift_7_.. ((-0.99862828166482709)*(230.92411665124405 - x_0_1_)*(63.919646628092266 - y_0_1_) + (q_0_1_0_ + 10000 + 100)*ecc_0_1_0_*0.5*0.99863016069851318*s2t_0_1_0_)*W_0_1_0_1_ + ((-0.99862828166482709)*(63.919646628092266 - y_0_1_)*(63.919646628092266 - y_0_1_) + (q_0_1_0_ + 10000 + 100)*ecc_0_1_0_*0.5*(1 + (-0.99863016069851318)*c2t_0_1_0_))*W_0_1_0_2_ =e= 1 ;
lift_8_.. q_0_1_1_ - ((856.37298006130038 - x_0_1_)*(856.37298006130038 - x_0_1_) + (104.05426726941809 - y_0_1_)*(104.05426726941809 - y_0_1_) + 1.0000000000000001e-09) =e= 0 ;
lift_9_.. c2t_0_1_1_*q_0_1_1_ - ((856.37298006130038 - x_0_1_)*(856.37298006130038 - x_0_1_) - (104.05426726941809 - y_0_1_)*(104.05426726941809 - y_0_1_)) =e= 0 ;
lift_10_.. s2t_0_1_1_*q_0_1_1_ - 2*(856.37298006130038 - x_0_1_)*(104.05426726941809 - y_0_1_) =e= 0 ;
lift_11_.. ecc_0_1_1_*(q_0_1_1_ + 10000) - 0.5*(q_0_1_1_ + 10000 + 0.99863016069851318*(q_0_1_1_ + (-10000))) =e= 0 ;
lift_12_.. ((-0.99862828166482709)*(856.37298006130038 - x_0_1_)*(856.37298006130038 - x_0_1_) + (q_0_1_1_ + 10000 + 100)*ecc_0_1_1_*0.5*(1 + 0.99863016069851318*c2t_0_1_1_))*W_0_1_1_0_ + ((-0.99862828166482709)*(856.37298006130038 - x_0_1_)*(104.05426726941809 - y_0_1_) + (q_0_1_1_ + 10000 + 100)*ecc_0_1_1_*0.5*0.99863016069851318*s2t_0_1_1_)*W_0_1_1_1_ =e= 1 ;
lift_13_.. ((-0.99862828166482709)*(856.37298006130038 - x_0_1_)*(856.37298006130038 - x_0_1_) + (q_0_1_1_ + 10000 + 100)*ecc_0_1_1_*0.5*(1 + 0.99863016069851318*c2t_0_1_1_))*W_0_1_1_1_ + ((-0.99862828166482709)*(856.37298006130038 - x_0_1_)*(104.05426726941809 - y_0_1_) + (q_0_1_1_ + 10000 + 100)*ecc_0_1_1_*0.5*0.99863016069851318*s2t_0_1_1_)*W_0_1_1_2_ =e= 0 ;
lift_14_.. ((-0.99862828166482709)*(856.37298006130038 - x_0_1_)*(104.05426726941809 - y_0_1_) + (q_0_1_1_ + 10000 + 100)*ecc_0_1_1_*0.5*0.99863016069851318*s2t_0_1_1_)*W_0_1_1_1_ + ((-0.99862828166482709)*(104.05426726941809 - y_0_1_)*(104.05426726941809 - y_0_1_) + (q_0_1_1_ + 10000 + 100)*ecc_0_1_1_*0.5*(1 + (-0.99863016069851318)*c2t_0_1_1_))*W_0_1_1_2_ =e= 1 ;
lift_15_.. q_0_1_2_ - ((809.5718037475927 - x_0_1_)*(809.5718037475927 - x_0_1_) + (79.36814613960078 - y_0_1_)*(79.36814613960078 - y_0_1_) + 1.0000000000000001e-09) =e= 0 ;
lift_16_.. c2t_0_1_2_*q_0_1_2_ - ((809.5718037475927 - x_0_1_)*(809.5718037475927 - x_0_1_) - (79.36814613960078 - y_0_1_)*(79.36814613960078 - y_0_1_)) =e= 0 ;
lift_17_.. s2t_0_1_2_*q_0_1_2_ - 2*(809.5718037475927 - x_0_1_)*(79.36814613960078 - y_0_1_) =e= 0 ;
lift_18_.. ecc_0_1_2_*(q_0_1_2_ + 10000) - 0.5*(q_0_1_2_ + 10000 + 0.99863016069851318*(q_0_1_2_ + (-10000))) =e= 0 ;
lift_19_.. ((-0.99862828166482709)*(809.5718037475927 - x_0_1_)*(809.5718037475927 - x_0_1_) + (q_0_1_2_ + 10000 + 100)*ecc_0_1_2_*0.5*(1 + 0.99863016069851318*c2t_0_1_2_))*W_0_1_2_0_ + ((-0.99862828166482709)*(809.5718037475927 - x_0_1_)*(79.36814613960078 - y_0_1_) + (q_0_1_2_ + 10000 + 100)*ecc_0_1_2_*0.5*0.99863016069851318*s2t_0_1_2_)*W_0_1_2_1_ =e= 1 ;
lift_20_.. ((-0.99862828166482709)*(809.5718037475927 - x_0_1_)*(809.5718037475927 - x_0_1_) + (q_0_1_2_ + 10000 + 100)*ecc_0_1_2_*0.5*(1 + 0.99863016069851318*c2t_0_1_2_))*W_0_1_2_1_ + ((-0.99862828166482709)*(809.5718037475927 - x_0_1_)*(79.36814613960078 - y_0_1_) + (q_0_1_2_ + 10000 + 100)*ecc_0_1_2_*0.5*0.99863016069851318*s2t_0_1_2_)*W_0_1_2_2_ =e= 0 ;
lift_21_.. ((-0.99862828166482709)*(809.5718037475927 - x_0_1_)*(79.36814613960078 - y_0_1_) + (q_0_1_2_ + 10000 + 100)*ecc_0_1_2_*0.5*0.99863016069851318*s2t_0_1_2_)*W_0_1_2_1_ + ((-0.99862828166482709)*(79.36814613960078 - y_0_1_)*(79.36814613960078 - y_0_1_) + (q_0_1_2_ + 10000 + 100)*ecc_0_1_2_*0.5*(1 + (-0.99863016069851318)*c2t_0_1_2_))*W_0_1_2_2_ =e= 1 ;
c10_14_update_1_.. Sp_0_1_0_0_*(Ym_0_1_0_0_ + counts_0_1_0_*W_0_1_0_0_) + Sp_0_1_0_1_*(Ym_0_1_1_0_ + counts_0_1_0_*W_0_1_0_1_) + Sp_0_1_0_2_*Ym_0_1_2_0_ + Sp_0_1_0_3_*Ym_0_1_3_0_ =e= 1 ;
c10_14_update_2_.. Sp_0_1_0_0_*(Ym_0_1_0_1_ + counts_0_1_0_*W_0_1_0_1_) + Sp_0_1_0_1_*(Ym_0_1_1_1_ + counts_0_1_0_*W_0_1_0_2_) + Sp_0_1_0_2_*Ym_0_1_2_1_ + Sp_0_1_0_3_*Ym_0_1_3_1_ =e= 0 ;
c10_14_update_3_.. Sp_0_1_0_0_*Ym_0_1_0_2_ + Sp_0_1_0_1_*Ym_0_1_1_2_ + Sp_0_1_0_2_*Ym_0_1_2_2_ + Sp_0_1_0_3_*Ym_0_1_3_2_ =e= 0 ;
c10_14_update_4_.. Sp_0_1_0_0_*Ym_0_1_0_3_ + Sp_0_1_0_1_*Ym_0_1_1_3_ + Sp_0_1_0_2_*Ym_0_1_2_3_ + Sp_0_1_0_3_*Ym_0_1_3_3_ =e= 0 ;
c10_14_update_5_.. Sp_0_1_1_0_*(Ym_0_1_0_0_ + counts_0_1_0_*W_0_1_0_0_) + Sp_0_1_1_1_*(Ym_0_1_1_0_ + counts_0_1_0_*W_0_1_0_1_) + Sp_0_1_1_2_*Ym_0_1_2_0_ + Sp_0_1_1_3_*Ym_0_1_3_0_ =e= 0 ;
c10_14_update_6_.. Sp_0_1_1_0_*(Ym_0_1_0_1_ + counts_0_1_0_*W_0_1_0_1_) + Sp_0_1_1_1_*(Ym_0_1_1_1_ + counts_0_1_0_*W_0_1_0_2_) + Sp_0_1_1_2_*Ym_0_1_2_1_ + Sp_0_1_1_3_*Ym_0_1_3_1_ =e= 1 ;
c10_14_update_7_.. Sp_0_1_1_0_*Ym_0_1_0_2_ + Sp_0_1_1_1_*Ym_0_1_1_2_ + Sp_0_1_1_2_*Ym_0_1_2_2_ + Sp_0_1_1_3_*Ym_0_1_3_2_ =e= 0 ;
c10_14_update_8_.. Sp_0_1_1_0_*Ym_0_1_0_3_ + Sp_0_1_1_1_*Ym_0_1_1_3_ + Sp_0_1_1_2_*Ym_0_1_2_3_ + Sp_0_1_1_3_*Ym_0_1_3_3_ =e= 0 ;
c10_14_update_9_.. Sp_0_1_2_0_*(Ym_0_1_0_0_ + counts_0_1_0_*W_0_1_0_0_) + Sp_0_1_2_1_*(Ym_0_1_1_0_ + counts_0_1_0_*W_0_1_0_1_) + Sp_0_1_2_2_*Ym_0_1_2_0_ + Sp_0_1_2_3_*Ym_0_1_3_0_ =e= 0 ;
c10_14_update_10_.. Sp_0_1_2_0_*(Ym_0_1_0_1_ + counts_0_1_0_*W_0_1_0_1_) + Sp_0_1_2_1_*(Ym_0_1_1_1_ + counts_0_1_0_*W_0_1_0_2_) + Sp_0_1_2_2_*Ym_0_1_2_1_ + Sp_0_1_2_3_*Ym_0_1_3_1_ =e= 0 ;
c10_14_update_11_.. Sp_0_1_2_0_*Ym_0_1_0_2_ + Sp_0_1_2_1_*Ym_0_1_1_2_ + Sp_0_1_2_2_*Ym_0_1_2_2_ + Sp_0_1_2_3_*Ym_0_1_3_2_ =e= 1 ;
c10_14_update_12_.. Sp_0_1_2_0_*Ym_0_1_0_3_ + Sp_0_1_2_1_*Ym_0_1_1_3_ + Sp_0_1_2_2_*Ym_0_1_2_3_ + Sp_0_1_2_3_*Ym_0_1_3_3_ =e= 0 ;
c10_14_update_13_.. Sp_0_1_3_0_*(Ym_0_1_0_0_ + counts_0_1_0_*W_0_1_0_0_) + Sp_0_1_3_1_*(Ym_0_1_1_0_ + counts_0_1_0_*W_0_1_0_1_) + Sp_0_1_3_2_*Ym_0_1_2_0_ + Sp_0_1_3_3_*Ym_0_1_3_0_ =e= 0 ;
c10_14_update_14_.. Sp_0_1_3_0_*(Ym_0_1_0_1_ + counts_0_1_0_*W_0_1_0_1_) + Sp_0_1_3_1_*(Ym_0_1_1_1_ + counts_0_1_0_*W_0_1_0_2_) + Sp_0_1_3_2_*Ym_0_1_2_1_ + Sp_0_1_3_3_*Ym_0_1_3_1_ =e= 0 ;
c10_14_update_15_.. Sp_0_1_3_0_*Ym_0_1_0_2_ + Sp_0_1_3_1_*Ym_0_1_1_2_ + Sp_0_1_3_2_*Ym_0_1_2_2_ + Sp_0_1_3_3_*Ym_0_1_3_2_ =e= 0 ;
c10_14_update_16_.. Sp_0_1_3_0_*Ym_0_1_0_3_ + Sp_0_1_3_1_*Ym_0_1_1_3_ + Sp_0_1_3_2_*Ym_0_1_2_3_ + Sp_0_1_3_3_*Ym_0_1_3_3_ =e= 1 ;
c10_14_update_17_.. Sp_1_1_0_0_*(Ym_1_1_0_0_ + counts_0_1_1_*W_0_1_1_0_) + Sp_1_1_0_1_*(Ym_1_1_1_0_ + counts_0_1_1_*W_0_1_1_1_) + Sp_1_1_0_2_*Ym_1_1_2_0_ + Sp_1_1_0_3_*Ym_1_1_3_0_ =e= 1 ;
c10_14_update_18_.. Sp_1_1_0_0_*(Ym_1_1_0_1_ + counts_0_1_1_*W_0_1_1_1_) + Sp_1_1_0_1_*(Ym_1_1_1_1_ + counts_0_1_1_*W_0_1_1_2_) + Sp_1_1_0_2_*Ym_1_1_2_1_ + Sp_1_1_0_3_*Ym_1_1_3_1_ =e= 0 ;
c10_14_update_19_.. Sp_1_1_0_0_*Ym_1_1_0_2_ + Sp_1_1_0_1_*Ym_1_1_1_2_ + Sp_1_1_0_2_*Ym_1_1_2_2_ + Sp_1_1_0_3_*Ym_1_1_3_2_ =e= 0 ;
c10_14_update_20_.. Sp_1_1_0_0_*Ym_1_1_0_3_ + Sp_1_1_0_1_*Ym_1_1_1_3_ + Sp_1_1_0_2_*Ym_1_1_2_3_ + Sp_1_1_0_3_*Ym_1_1_3_3_ =e= 0 ;
c10_14_update_21_.. Sp_1_1_1_0_*(Ym_1_1_0_0_ + counts_0_1_1_*W_0_1_1_0_) + Sp_1_1_1_1_*(Ym_1_1_1_0_ + counts_0_1_1_*W_0_1_1_1_) + Sp_1_1_1_2_*Ym_1_1_2_0_ + Sp_1_1_1_3_*Ym_1_1_3_0_ =e= 0 ;
c10_14_update_22_.. Sp_1_1_1_0_*(Ym_1_1_0_1_ + counts_0_1_1_*W_0_1_1_1_) + Sp_1_1_1_1_*(Ym_1_1_1_1_ + counts_0_1_1_*W_0_1_1_2_) + Sp_1_1_1_2_*Ym_1_1_2_1_ + Sp_1_1_1_3_*Ym_1_1_3_1_ =e= 1 ;
c10_14_update_23_.. Sp_1_1_1_0_*Ym_1_1_0_2_ + Sp_1_1_1_1_*Ym_1_1_1_2_ + Sp_1_1_1_2_*Ym_1_1_2_2_ + Sp_1_1_1_3_*Ym_1_1_3_2_ =e= 0 ;
c10_14_update_24_.. Sp_1_1_1_0_*Ym_1_1_0_3_ + Sp_1_1_1_1_*Ym_1_1_1_3_ + Sp_1_1_1_2_*Ym_1_1_2_3_ + Sp_1_1_1_3_*Ym_1_1_3_3_ =e= 0 ;
c10_14_update_25_.. Sp_1_1_2_0_*(Ym_1_1_0_0_ + counts_0_1_1_*W_0_1_1_0_) + Sp_1_1_2_1_*(Ym_1_1_1_0_ + counts_0_1_1_*W_0_1_1_1_) + Sp_1_1_2_2_*Ym_1_1_2_0_ + Sp_1_1_2_3_*Ym_1_1_3_0_ =e= 0 ;
c10_14_update_26_.. Sp_1_1_2_0_*(Ym_1_1_0_1_ + counts_0_1_1_*W_0_1_1_1_) + Sp_1_1_2_1_*(Ym_1_1_1_1_ + counts_0_1_1_*W_0_1_1_2_) + Sp_1_1_2_2_*Ym_1_1_2_1_ + Sp_1_1_2_3_*Ym_1_1_3_1_ =e= 0 ;
c10_14_update_27_.. Sp_1_1_2_0_*Ym_1_1_0_2_ + Sp_1_1_2_1_*Ym_1_1_1_2_ + Sp_1_1_2_2_*Ym_1_1_2_2_ + Sp_1_1_2_3_*Ym_1_1_3_2_ =e= 1 ;
c10_14_update_28_.. Sp_1_1_2_0_*Ym_1_1_0_3_ + Sp_1_1_2_1_*Ym_1_1_1_3_ + Sp_1_1_2_2_*Ym_1_1_2_3_ + Sp_1_1_2_3_*Ym_1_1_3_3_ =e= 0 ;
c10_14_update_29_.. Sp_1_1_3_0_*(Ym_1_1_0_0_ + counts_0_1_1_*W_0_1_1_0_) + Sp_1_1_3_1_*(Ym_1_1_1_0_ + counts_0_1_1_*W_0_1_1_1_) + Sp_1_1_3_2_*Ym_1_1_2_0_ + Sp_1_1_3_3_*Ym_1_1_3_0_ =e= 0 ;
c10_14_update_30_.. Sp_1_1_3_0_*(Ym_1_1_0_1_ + counts_0_1_1_*W_0_1_1_1_) + Sp_1_1_3_1_*(Ym_1_1_1_1_ + counts_0_1_1_*W_0_1_1_2_) + Sp_1_1_3_2_*Ym_1_1_2_1_ + Sp_1_1_3_3_*Ym_1_1_3_1_ =e= 0 ;
c10_14_update_31_.. Sp_1_1_3_0_*Ym_1_1_0_2_ + Sp_1_1_3_1_*Ym_1_1_1_2_ + Sp_1_1_3_2_*Ym_1_1_2_2_ + Sp_1_1_3_3_*Ym_1_1_3_2_ =e= 0 ;
c10_14_update_32_.. Sp_1_1_3_0_*Ym_1_1_0_3_ + Sp_1_1_3_1_*Ym_1_1_1_3_ + Sp_1_1_3_2_*Ym_1_1_2_3_ + Sp_1_1_3_3_*Ym_1_1_3_3_ =e= 1 ;
c10_14_update_33_.. Sp_2_1_0_0_*(Ym_2_1_0_0_ + counts_0_1_2_*W_0_1_2_0_) + Sp_2_1_0_1_*(Ym_2_1_1_0_ + counts_0_1_2_*W_0_1_2_1_) + Sp_2_1_0_2_*Ym_2_1_2_0_ + Sp_2_1_0_3_*Ym_2_1_3_0_ =e= 1 ;
c10_14_update_34_.. Sp_2_1_0_0_*(Ym_2_1_0_1_ + counts_0_1_2_*W_0_1_2_1_) + Sp_2_1_0_1_*(Ym_2_1_1_1_ + counts_0_1_2_*W_0_1_2_2_) + Sp_2_1_0_2_*Ym_2_1_2_1_ + Sp_2_1_0_3_*Ym_2_1_3_1_ =e= 0 ;
c10_14_update_35_.. Sp_2_1_0_0_*Ym_2_1_0_2_ + Sp_2_1_0_1_*Ym_2_1_1_2_ + Sp_2_1_0_2_*Ym_2_1_2_2_ + Sp_2_1_0_3_*Ym_2_1_3_2_ =e= 0 ;
c10_14_update_36_.. Sp_2_1_0_0_*Ym_2_1_0_3_ + Sp_2_1_0_1_*Ym_2_1_1_3_ + Sp_2_1_0_2_*Ym_2_1_2_3_ + Sp_2_1_0_3_*Ym_2_1_3_3_ =e= 0 ;
c10_14_update_37_.. Sp_2_1_1_0_*(Ym_2_1_0_0_ + counts_0_1_2_*W_0_1_2_0_) + Sp_2_1_1_1_*(Ym_2_1_1_0_ + counts_0_1_2_*W_0_1_2_1_) + Sp_2_1_1_2_*Ym_2_1_2_0_ + Sp_2_1_1_3_*Ym_2_1_3_0_ =e= 0 ;
c10_14_update_38_.. Sp_2_1_1_0_*(Ym_2_1_0_1_ + counts_0_1_2_*W_0_1_2_1_) + Sp_2_1_1_1_*(Ym_2_1_1_1_ + counts_0_1_2_*W_0_1_2_2_) + Sp_2_1_1_2_*Ym_2_1_2_1_ + Sp_2_1_1_3_*Ym_2_1_3_1_ =e= 1 ;
c10_14_update_39_.. Sp_2_1_1_0_*Ym_2_1_0_2_ + Sp_2_1_1_1_*Ym_2_1_1_2_ + Sp_2_1_1_2_*Ym_2_1_2_2_ + Sp_2_1_1_3_*Ym_2_1_3_2_ =e= 0 ;
c10_14_update_40_.. Sp_2_1_1_0_*Ym_2_1_0_3_ + Sp_2_1_1_1_*Ym_2_1_1_3_ + Sp_2_1_1_2_*Ym_2_1_2_3_ + Sp_2_1_1_3_*Ym_2_1_3_3_ =e= 0 ;
c10_14_update_41_.. Sp_2_1_2_0_*(Ym_2_1_0_0_ + counts_0_1_2_*W_0_1_2_0_) + Sp_2_1_2_1_*(Ym_2_1_1_0_ + counts_0_1_2_*W_0_1_2_1_) + Sp_2_1_2_2_*Ym_2_1_2_0_ + Sp_2_1_2_3_*Ym_2_1_3_0_ =e= 0 ;
c10_14_update_42_.. Sp_2_1_2_0_*(Ym_2_1_0_1_ + counts_0_1_2_*W_0_1_2_1_) + Sp_2_1_2_1_*(Ym_2_1_1_1_ + counts_0_1_2_*W_0_1_2_2_) + Sp_2_1_2_2_*Ym_2_1_2_1_ + Sp_2_1_2_3_*Ym_2_1_3_1_ =e= 0 ;
c10_14_update_43_.. Sp_2_1_2_0_*Ym_2_1_0_2_ + Sp_2_1_2_1_*Ym_2_1_1_2_ + Sp_2_1_2_2_*Ym_2_1_2_2_ + Sp_2_1_2_3_*Ym_2_1_3_2_ =e= 1 ;
c10_14_update_44_.. Sp_2_1_2_0_*Ym_2_1_0_3_ + Sp_2_1_2_1_*Ym_2_1_1_3_ + Sp_2_1_2_2_*Ym_2_1_2_3_ + Sp_2_1_2_3_*Ym_2_1_3_3_ =e= 0 ;
c10_14_update_45_.. Sp_2_1_3_0_*(Ym_2_1_0_0_ + counts_0_1_2_*W_0_1_2_0_) + Sp_2_1_3_1_*(Ym_2_1_1_0_ + counts_0_1_2_*W_0_1_2_1_) + Sp_2_1_3_2_*Ym_2_1_2_0_ + Sp_2_1_3_3_*Ym_2_1_3_0_ =e= 0 ;
c10_14_update_46_.. Sp_2_1_3_0_*(Ym_2_1_0_1_ + counts_0_1_2_*W_0_1_2_1_) + Sp_2_1_3_1_*(Ym_2_1_1_1_ + counts_0_1_2_*W_0_1_2_2_) + Sp_2_1_3_2_*Ym_2_1_2_1_ + Sp_2_1_3_3_*Ym_2_1_3_1_ =e= 0 ;
c10_14_update_47_.. Sp_2_1_3_0_*Ym_2_1_0_2_ + Sp_2_1_3_1_*Ym_2_1_1_2_ + Sp_2_1_3_2_*Ym_2_1_2_2_ + Sp_2_1_3_3_*Ym_2_1_3_2_ =e= 0 ;
c10_14_update_48_.. Sp_2_1_3_0_*Ym_2_1_0_3_ + Sp_2_1_3_1_*Ym_2_1_1_3_ + Sp_2_1_3_2_*Ym_2_1_2_3_ + Sp_2_1_3_3_*Ym_2_1_3_3_ =e= 1 ;
obj.. GAMS_OBJECTIVE =e= 3.2934203139187838e-06*(Sp_0_1_0_0_*Sp_0_1_1_1_ - power(Sp_0_1_0_1_, 2)) + 2.8861635429702408e-06*(Sp_1_1_0_0_*Sp_1_1_1_1_ - power(Sp_1_1_0_1_, 2)) + 3.0670090406026142e-06*(Sp_2_1_0_0_*Sp_2_1_1_1_ - power(Sp_2_1_0_1_, 2)) ;

Sm_0_1_0_0_.up = 8.084767057458519;
Sm_0_1_1_1_.up = 4.432766795110484;
Sm_0_1_2_2_.up = 3.8272171446919145;
Sm_0_1_3_3_.up = 2.487536491699512;
Sm_1_1_0_0_.up = 90.25930490131621;
Sm_1_1_1_1_.up = 198.95591430321298;
Sm_1_1_2_2_.up = 8.412365137570438;
Sm_1_1_3_3_.up = 16.565142890543726;
Sm_2_1_0_0_.up = 89.00675865986406;
Sm_2_1_1_1_.up = 186.78197797395399;
Sm_2_1_2_2_.up = 8.345031228570256;
Sm_2_1_3_3_.up = 16.606995463121763;
Ym_0_1_0_0_.up = 12.000000000000004;
Ym_0_1_1_1_.up = 12.000000000000004;
Ym_0_1_2_2_.up = 4.0000000000000009;
Ym_0_1_3_3_.up = 4.0000000000000009;
Ym_1_1_0_0_.up = 12.000000000000004;
Ym_1_1_1_1_.up = 12.000000000000004;
Ym_1_1_2_2_.up = 4.0000000000000009;
Ym_1_1_3_3_.up = 4.0000000000000009;
Ym_2_1_0_0_.up = 12.000000000000004;
Ym_2_1_1_1_.up = 12.000000000000004;
Ym_2_1_2_2_.up = 4.0000000000000009;
Ym_2_1_3_3_.up = 4.0000000000000009;
W_0_1_0_0_.up = 1461026301466.4905;
W_0_1_0_2_.up = 1461026301466.4905;
W_0_1_1_0_.up = 0.010323040081261213;
W_0_1_1_2_.up = 0.010323040081261213;
W_0_1_2_0_.up = 0.010381622083841045;
W_0_1_2_2_.up = 0.010381622083841045;
Sp_0_1_0_0_.up = 8.084767057458519;
Sp_0_1_1_1_.up = 4.432766795110484;
Sp_0_1_2_2_.up = 3.8272171446919145;
Sp_0_1_3_3_.up = 2.487536491699512;
Sp_1_1_0_0_.up = 90.25930490131621;
Sp_1_1_1_1_.up = 198.95591430321298;
Sp_1_1_2_2_.up = 8.412365137570438;
Sp_1_1_3_3_.up = 16.565142890543726;
Sp_2_1_0_0_.up = 89.00675865986406;
Sp_2_1_1_1_.up = 186.78197797395399;
Sp_2_1_2_2_.up = 8.345031228570256;
Sp_2_1_3_3_.up = 16.606995463121763;
x_0_0_.lo = 249.86254703257995;
x_0_0_.up = 249.86254703257995;
y_0_0_.lo = 43.15838042371667;
y_0_0_.up = 43.15838042371667;
x_0_1_.lo = 211.86414703257995;
x_0_1_.up = 287.86094703257993;
S_0_0_.lo = 22.352;
S_0_0_.up = 37.998399999999997;
delta_0_0_.lo = -0.5235987755982988;
delta_0_0_.up = 0.5235987755982988;
y_0_1_.lo = 5.159980423716675;
y_0_1_.up = 81.156780423716668;
Sm_0_1_0_1_.lo = -5.986475336832619;
Sm_0_1_0_1_.up = 5.986475336832619;
Sm_0_1_1_0_.lo = -5.986475336832619;
Sm_0_1_1_0_.up = 5.986475336832619;
Sp_0_1_0_1_.lo = -5.986475336832619;
Sp_0_1_0_1_.up = 5.986475336832619;
Sp_0_1_1_0_.lo = -5.986475336832619;
Sp_0_1_1_0_.up = 5.986475336832619;
Ym_0_1_0_1_.lo = -12.000000000000004;
Ym_0_1_0_1_.up = 12.000000000000004;
Ym_0_1_1_0_.lo = -12.000000000000004;
Ym_0_1_1_0_.up = 12.000000000000004;
Sm_0_1_0_2_.lo = -5.5625676708823635;
Sm_0_1_0_2_.up = 5.5625676708823635;
Sm_0_1_2_0_.lo = -5.5625676708823635;
Sm_0_1_2_0_.up = 5.5625676708823635;
Sp_0_1_0_2_.lo = -5.5625676708823635;
Sp_0_1_0_2_.up = 5.5625676708823635;
Sp_0_1_2_0_.lo = -5.5625676708823635;
Sp_0_1_2_0_.up = 5.5625676708823635;
Ym_0_1_0_2_.lo = -6.928203230275511;
Ym_0_1_0_2_.up = 6.928203230275511;
Ym_0_1_2_0_.lo = -6.928203230275511;
Ym_0_1_2_0_.up = 6.928203230275511;
Sm_0_1_0_3_.lo = -4.4845460285650045;
Sm_0_1_0_3_.up = 4.4845460285650045;
Sm_0_1_3_0_.lo = -4.4845460285650045;
Sm_0_1_3_0_.up = 4.4845460285650045;
Sp_0_1_0_3_.lo = -4.4845460285650045;
Sp_0_1_0_3_.up = 4.4845460285650045;
Sp_0_1_3_0_.lo = -4.4845460285650045;
Sp_0_1_3_0_.up = 4.4845460285650045;
Ym_0_1_0_3_.lo = -6.928203230275511;
Ym_0_1_0_3_.up = 6.928203230275511;
Ym_0_1_3_0_.lo = -6.928203230275511;
Ym_0_1_3_0_.up = 6.928203230275511;
Sm_0_1_1_2_.lo = -4.118878618831571;
Sm_0_1_1_2_.up = 4.118878618831571;
Sm_0_1_2_1_.lo = -4.118878618831571;
Sm_0_1_2_1_.up = 4.118878618831571;
Sp_0_1_1_2_.lo = -4.118878618831571;
Sp_0_1_1_2_.up = 4.118878618831571;
Sp_0_1_2_1_.lo = -4.118878618831571;
Sp_0_1_2_1_.up = 4.118878618831571;
Ym_0_1_1_2_.lo = -6.928203230275511;
Ym_0_1_1_2_.up = 6.928203230275511;
Ym_0_1_2_1_.lo = -6.928203230275511;
Ym_0_1_2_1_.up = 6.928203230275511;
Sm_0_1_1_3_.lo = -3.3206428838451183;
Sm_0_1_1_3_.up = 3.3206428838451183;
Sm_0_1_3_1_.lo = -3.3206428838451183;
Sm_0_1_3_1_.up = 3.3206428838451183;
Sp_0_1_1_3_.lo = -3.3206428838451183;
Sp_0_1_1_3_.up = 3.3206428838451183;
Sp_0_1_3_1_.lo = -3.3206428838451183;
Sp_0_1_3_1_.up = 3.3206428838451183;
Ym_0_1_1_3_.lo = -6.928203230275511;
Ym_0_1_1_3_.up = 6.928203230275511;
Ym_0_1_3_1_.lo = -6.928203230275511;
Ym_0_1_3_1_.up = 6.928203230275511;
Sm_0_1_2_3_.lo = -3.085505195114594;
Sm_0_1_2_3_.up = 3.085505195114594;
Sm_0_1_3_2_.lo = -3.085505195114594;
Sm_0_1_3_2_.up = 3.085505195114594;
Sp_0_1_2_3_.lo = -3.085505195114594;
Sp_0_1_2_3_.up = 3.085505195114594;
Sp_0_1_3_2_.lo = -3.085505195114594;
Sp_0_1_3_2_.up = 3.085505195114594;
Ym_0_1_2_3_.lo = -4.0000000000000009;
Ym_0_1_2_3_.up = 4.0000000000000009;
Ym_0_1_3_2_.lo = -4.0000000000000009;
Ym_0_1_3_2_.up = 4.0000000000000009;
Sm_1_1_0_1_.lo = -134.00605408343998;
Sm_1_1_0_1_.up = 134.00605408343998;
Sm_1_1_1_0_.lo = -134.00605408343998;
Sm_1_1_1_0_.up = 134.00605408343998;
Sp_1_1_0_1_.lo = -134.00605408343998;
Sp_1_1_0_1_.up = 134.00605408343998;
Sp_1_1_1_0_.lo = -134.00605408343998;
Sp_1_1_1_0_.up = 134.00605408343998;
Ym_1_1_0_1_.lo = -12.000000000000004;
Ym_1_1_0_1_.up = 12.000000000000004;
Ym_1_1_1_0_.lo = -12.000000000000004;
Ym_1_1_1_0_.up = 12.000000000000004;
Sm_1_1_0_2_.lo = -27.555294044759769;
Sm_1_1_0_2_.up = 27.555294044759769;
Sm_1_1_2_0_.lo = -27.555294044759769;
Sm_1_1_2_0_.up = 27.555294044759769;
Sp_1_1_0_2_.lo = -27.555294044759769;
Sp_1_1_0_2_.up = 27.555294044759769;
Sp_1_1_2_0_.lo = -27.555294044759769;
Sp_1_1_2_0_.up = 27.555294044759769;
Ym_1_1_0_2_.lo = -6.928203230275511;
Ym_1_1_0_2_.up = 6.928203230275511;
Ym_1_1_2_0_.lo = -6.928203230275511;
Ym_1_1_2_0_.up = 6.928203230275511;
Sm_1_1_0_3_.lo = -38.66727664177368;
Sm_1_1_0_3_.up = 38.66727664177368;
Sm_1_1_3_0_.lo = -38.66727664177368;
Sm_1_1_3_0_.up = 38.66727664177368;
Sp_1_1_0_3_.lo = -38.66727664177368;
Sp_1_1_0_3_.up = 38.66727664177368;
Sp_1_1_3_0_.lo = -38.66727664177368;
Sp_1_1_3_0_.up = 38.66727664177368;
Ym_1_1_0_3_.lo = -6.928203230275511;
Ym_1_1_0_3_.up = 6.928203230275511;
Ym_1_1_3_0_.lo = -6.928203230275511;
Ym_1_1_3_0_.up = 6.928203230275511;
Sm_1_1_1_2_.lo = -40.910754055600108;
Sm_1_1_1_2_.up = 40.910754055600108;
Sm_1_1_2_1_.lo = -40.910754055600108;
Sm_1_1_2_1_.up = 40.910754055600108;
Sp_1_1_1_2_.lo = -40.910754055600108;
Sp_1_1_1_2_.up = 40.910754055600108;
Sp_1_1_2_1_.lo = -40.910754055600108;
Sp_1_1_2_1_.up = 40.910754055600108;
Ym_1_1_1_2_.lo = -6.928203230275511;
Ym_1_1_1_2_.up = 6.928203230275511;
Ym_1_1_2_1_.lo = -6.928203230275511;
Ym_1_1_2_1_.up = 6.928203230275511;
Sm_1_1_1_3_.lo = -57.40847628487883;
Sm_1_1_1_3_.up = 57.40847628487883;
Sm_1_1_3_1_.lo = -57.40847628487883;
Sm_1_1_3_1_.up = 57.40847628487883;
Sp_1_1_1_3_.lo = -57.40847628487883;
Sp_1_1_1_3_.up = 57.40847628487883;
Sp_1_1_3_1_.lo = -57.40847628487883;
Sp_1_1_3_1_.up = 57.40847628487883;
Ym_1_1_1_3_.lo = -6.928203230275511;
Ym_1_1_1_3_.up = 6.928203230275511;
Ym_1_1_3_1_.lo = -6.928203230275511;
Ym_1_1_3_1_.up = 6.928203230275511;
Sm_1_1_2_3_.lo = -11.804746102787762;
Sm_1_1_2_3_.up = 11.804746102787762;
Sm_1_1_3_2_.lo = -11.804746102787762;
Sm_1_1_3_2_.up = 11.804746102787762;
Sp_1_1_2_3_.lo = -11.804746102787762;
Sp_1_1_2_3_.up = 11.804746102787762;
Sp_1_1_3_2_.lo = -11.804746102787762;
Sp_1_1_3_2_.up = 11.804746102787762;
Ym_1_1_2_3_.lo = -4.0000000000000009;
Ym_1_1_2_3_.up = 4.0000000000000009;
Ym_1_1_3_2_.lo = -4.0000000000000009;
Ym_1_1_3_2_.up = 4.0000000000000009;
Sm_2_1_0_1_.lo = -128.93742061767705;
Sm_2_1_0_1_.up = 128.93742061767705;
Sm_2_1_1_0_.lo = -128.93742061767705;
Sm_2_1_1_0_.up = 128.93742061767705;
Sp_2_1_0_1_.lo = -128.93742061767705;
Sp_2_1_0_1_.up = 128.93742061767705;
Sp_2_1_1_0_.lo = -128.93742061767705;
Sp_2_1_1_0_.up = 128.93742061767705;
Ym_2_1_0_1_.lo = -12.000000000000004;
Ym_2_1_0_1_.up = 12.000000000000004;
Ym_2_1_1_0_.lo = -12.000000000000004;
Ym_2_1_1_0_.up = 12.000000000000004;
Sm_2_1_0_2_.lo = -27.253700309689723;
Sm_2_1_0_2_.up = 27.253700309689723;
Sm_2_1_2_0_.lo = -27.253700309689723;
Sm_2_1_2_0_.up = 27.253700309689723;
Sp_2_1_0_2_.lo = -27.253700309689723;
Sp_2_1_0_2_.up = 27.253700309689723;
Sp_2_1_2_0_.lo = -27.253700309689723;
Sp_2_1_2_0_.up = 27.253700309689723;
Ym_2_1_0_2_.lo = -6.928203230275511;
Ym_2_1_0_2_.up = 6.928203230275511;
Ym_2_1_2_0_.lo = -6.928203230275511;
Ym_2_1_2_0_.up = 6.928203230275511;
Sm_2_1_0_3_.lo = -38.44651918251555;
Sm_2_1_0_3_.up = 38.44651918251555;
Sm_2_1_3_0_.lo = -38.44651918251555;
Sm_2_1_3_0_.up = 38.44651918251555;
Sp_2_1_0_3_.lo = -38.44651918251555;
Sp_2_1_0_3_.up = 38.44651918251555;
Sp_2_1_3_0_.lo = -38.44651918251555;
Sp_2_1_3_0_.up = 38.44651918251555;
Ym_2_1_0_3_.lo = -6.928203230275511;
Ym_2_1_0_3_.up = 6.928203230275511;
Ym_2_1_3_0_.lo = -6.928203230275511;
Ym_2_1_3_0_.up = 6.928203230275511;
Sm_2_1_1_2_.lo = -39.48039309741948;
Sm_2_1_1_2_.up = 39.48039309741948;
Sm_2_1_2_1_.lo = -39.48039309741948;
Sm_2_1_2_1_.up = 39.48039309741948;
Sp_2_1_1_2_.lo = -39.48039309741948;
Sp_2_1_1_2_.up = 39.48039309741948;
Sp_2_1_2_1_.lo = -39.48039309741948;
Sp_2_1_2_1_.up = 39.48039309741948;
Ym_2_1_1_2_.lo = -6.928203230275511;
Ym_2_1_1_2_.up = 6.928203230275511;
Ym_2_1_2_1_.lo = -6.928203230275511;
Ym_2_1_2_1_.up = 6.928203230275511;
Sm_2_1_1_3_.lo = -55.694590947473195;
Sm_2_1_1_3_.up = 55.694590947473195;
Sm_2_1_3_1_.lo = -55.694590947473195;
Sm_2_1_3_1_.up = 55.694590947473195;
Sp_2_1_1_3_.lo = -55.694590947473195;
Sp_2_1_1_3_.up = 55.694590947473195;
Sp_2_1_3_1_.lo = -55.694590947473195;
Sp_2_1_3_1_.up = 55.694590947473195;
Ym_2_1_1_3_.lo = -6.928203230275511;
Ym_2_1_1_3_.up = 6.928203230275511;
Ym_2_1_3_1_.lo = -6.928203230275511;
Ym_2_1_3_1_.up = 6.928203230275511;
Sm_2_1_2_3_.lo = -11.772251091124232;
Sm_2_1_2_3_.up = 11.772251091124232;
Sm_2_1_3_2_.lo = -11.772251091124232;
Sm_2_1_3_2_.up = 11.772251091124232;
Sp_2_1_2_3_.lo = -11.772251091124232;
Sp_2_1_2_3_.up = 11.772251091124232;
Sp_2_1_3_2_.lo = -11.772251091124232;
Sp_2_1_3_2_.up = 11.772251091124232;
Ym_2_1_2_3_.lo = -4.0000000000000009;
Ym_2_1_2_3_.up = 4.0000000000000009;
Ym_2_1_3_2_.lo = -4.0000000000000009;
Ym_2_1_3_2_.up = 4.0000000000000009;
q_0_1_0_.lo = 1.0000000000000001e-09;
q_0_1_0_.up = 6694.5010263236518;
c2t_0_1_0_.lo = -1;
c2t_0_1_0_.up = 1;
s2t_0_1_0_.lo = -1;
s2t_0_1_0_.up = 1;
ecc_0_1_0_.lo = 0.0006849196508433297;
ecc_0_1_0_.up = 0.40113597986348148;
W_0_1_0_1_.lo = -1461026301466.4905;
W_0_1_0_1_.up = 1461026301466.4905;
q_0_1_1_.lo = 323730.226602299;
q_0_1_1_.up = 425171.7158227639;
c2t_0_1_1_.lo = -1;
c2t_0_1_1_.up = 1;
s2t_0_1_1_.lo = -1;
s2t_0_1_1_.up = 1;
ecc_0_1_1_.lo = 0.96939180456852958;
ecc_0_1_1_.up = 0.97636712384407698;
W_0_1_1_1_.lo = -0.010323040081261213;
W_0_1_1_1_.up = 0.010323040081261213;
q_0_1_2_.lo = 272182.2180143136;
q_0_1_2_.up = 362761.2947546687;
c2t_0_1_2_.lo = -1;
c2t_0_1_2_.up = 1;
s2t_0_1_2_.lo = -1;
s2t_0_1_2_.up = 1;
ecc_0_1_2_.lo = 0.9639255307268257;
ecc_0_1_2_.up = 0.9725250092031694;
W_0_1_2_1_.lo = -0.010381622083841045;
W_0_1_2_1_.up = 0.010381622083841045;

MODEL GAMS_MODEL /all/ ;
option solprint=off;
option limrow=0;
option limcol=0;
option solvelink=5;
SOLVE GAMS_MODEL USING minlp minimizing GAMS_OBJECTIVE;

Scalars MODELSTAT 'model status', SOLVESTAT 'solve status';
MODELSTAT = GAMS_MODEL.modelstat;
SOLVESTAT = GAMS_MODEL.solvestat;

Scalar OBJEST 'best objective', OBJVAL 'objective value';
OBJEST = GAMS_MODEL.objest;
OBJVAL = GAMS_MODEL.objval;

Scalar NUMVAR 'number of variables';
NUMVAR = GAMS_MODEL.numvar

Scalar NUMEQU 'number of equations';
NUMEQU = GAMS_MODEL.numequ

Scalar NUMDVAR 'number of discrete variables';
NUMDVAR = GAMS_MODEL.numdvar

Scalar NUMNZ 'number of nonzeros';
NUMNZ = GAMS_MODEL.numnz

Scalar ETSOLVE 'time to execute solve statement';
ETSOLVE = GAMS_MODEL.etsolve

